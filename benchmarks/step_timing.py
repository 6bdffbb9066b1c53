"""Figures of a run timed step by step, shared by the simulator and agent benchmarks."""

from __future__ import annotations

import statistics


def step_figures(
    times_ns: list[int], sim_time: float, control_period: float, passed: bool
) -> dict[str, float]:
    """Summarise per-step wall times (nanoseconds) of one run.

    Args:
        times_ns: Wall time of each timed step.
        sim_time: Sim seconds the run covered.
        control_period: Sim seconds per step.
        passed: The referee's verdict (a benchmark of a failing run measures the wrong thing).

    Returns:
        steps, sim_time, steps_per_s, median_us, mean_us, p90_us, and the real-time factors by the
        median step (rtf_median) and over the whole run (rtf_mean).
    """
    total = sum(times_ns) / 1e9
    median_us = statistics.median(times_ns) / 1e3
    return {
        "steps": len(times_ns),
        "sim_time": sim_time,
        "steps_per_s": len(times_ns) / total,
        "median_us": median_us,
        "mean_us": total / len(times_ns) * 1e6,
        "p90_us": statistics.quantiles(times_ns, n=10)[-1] / 1e3,
        "rtf_median": control_period / (median_us * 1e-6),
        "rtf_mean": sim_time / total,
        "passed": float(passed),
    }
