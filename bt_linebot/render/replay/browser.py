"""Open a replay in headless Chromium, offline, and look at it: for the tests and the docs' screenshot.

Debian's ``chromium`` package is driven by the ``playwright`` package (the ``test`` extra) through
``executable_path``, so no browser is downloaded. The page is opened with the network cut (the
context is offline and every request other than the file itself is refused and recorded), and
every console error, page error and failed request is collected: a replay that needs the network or
throws is caught, not shown half-drawn.

From the command line, the docs' screenshot::

    python -m bt_linebot.render.replay.browser replay.html --time 9.4 -o docs/img/challenge2_replay.png
"""

from __future__ import annotations

import argparse
import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

CHROMIUM_ARGS: tuple[str, ...] = (
    "--no-sandbox",  # root (CI containers) cannot use Chromium's sandbox
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)
INSTALL_HINT = (
    "install Debian's browser with `apt-get install chromium` (or set BT_LINEBOT_CHROMIUM=/path/to/chromium)"
)
VIEWPORT: Any = {"width": 1500, "height": 1100}


def find_chromium() -> str | None:
    """The Chromium executable: ``$BT_LINEBOT_CHROMIUM``, else ``chromium`` on PATH, else None."""
    configured = os.environ.get("BT_LINEBOT_CHROMIUM")
    if configured:
        return configured if Path(configured).is_file() else None
    return shutil.which("chromium") or shutil.which("chromium-browser")


@dataclass
class PageProblems:
    """What went wrong while a page was open: each list should stay empty."""

    console_errors: list[str] = field(default_factory=list)
    page_errors: list[str] = field(default_factory=list)
    failed_requests: list[str] = field(default_factory=list)
    network_requests: list[str] = field(default_factory=list)

    def all(self) -> list[str]:
        """Every problem as one line each."""
        return (
            [f"console error: {m}" for m in self.console_errors]
            + [f"page error: {m}" for m in self.page_errors]
            + [f"failed request: {m}" for m in self.failed_requests]
            + [f"network request: {m}" for m in self.network_requests]
        )


@contextmanager
def chromium(executable: str | None = None) -> Iterator[Any]:
    """A fresh headless Chromium (its own throw-away profile), offline; yields the playwright context.

    Raises:
        RuntimeError: No Chromium was found, or playwright is not installed (the message says how).
    """
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as error:  # pragma: no cover - the test extra installs it
        raise RuntimeError("playwright is not installed: pip install -e '.[test]'") from error
    path = executable or find_chromium()
    if path is None:
        raise RuntimeError(f"no Chromium found: {INSTALL_HINT}")
    with (
        sync_playwright() as playwright,
        tempfile.TemporaryDirectory(prefix="bt-linebot-chromium-") as profile,
    ):
        context = playwright.chromium.launch_persistent_context(
            profile,
            executable_path=path,
            headless=True,
            args=list(CHROMIUM_ARGS),
            offline=True,
            viewport=VIEWPORT,
            device_scale_factor=1,
        )
        try:
            yield context
        finally:
            context.close()


def open_replay(context: Any, html_file: Path) -> tuple[Any, PageProblems]:
    """Open *html_file* in a new page of *context*; every request but the file itself is refused.

    Returns:
        The page (loaded) and the problems seen so far, which keep filling while the page is used.
    """
    url = Path(html_file).resolve().as_uri()
    problems = PageProblems()
    page = context.new_page()

    def route(request_route: Any) -> None:
        if request_route.request.url == url:
            request_route.continue_()
        else:
            problems.network_requests.append(request_route.request.url)
            request_route.abort()

    page.route("**/*", route)
    page.on("console", lambda m: problems.console_errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: problems.page_errors.append(str(e)))
    page.on("requestfailed", lambda r: problems.failed_requests.append(f"{r.url} ({r.failure})"))
    page.goto(url, wait_until="load")
    return page, problems


def wait_until_drawn(page: Any, timeout_ms: float = 15000) -> dict[str, Any]:
    """Wait for the replay's first frame; returns ``window.replay.state()``.

    Raises:
        playwright's TimeoutError: the page never drew (no hook, or no frame).
    """
    page.wait_for_function(
        "() => window.replay !== undefined && window.replay.state().frames > 0", timeout=timeout_ms
    )
    state: dict[str, Any] = page.evaluate("() => window.replay.state()")
    return state


def go_to_time(page: Any, seconds: float) -> dict[str, Any]:
    """Type *seconds* into the page's "go to" box, as a user would; returns the state after."""
    page.fill("#goto", f"{seconds:g}")
    page.press("#goto", "Enter")
    state: dict[str, Any] = page.evaluate("() => window.replay.state()")
    return state


def screenshot(html_file: Path, out: Path, *, time: float | None = None) -> dict[str, Any]:
    """Save a PNG of the replay at sim *time* (the first tick when None); returns the page's state."""
    with chromium() as context:
        page, problems = open_replay(context, html_file)
        state = wait_until_drawn(page)
        if time is not None:
            state = go_to_time(page, time)
        page.screenshot(path=str(out), full_page=True)
        if problems.all():
            raise RuntimeError("the replay had problems: " + "; ".join(problems.all()))
    return state


def main(argv: list[str] | None = None) -> int:
    """``python -m bt_linebot.render.replay.browser REPLAY.html [--time S] -o FILE.png``."""
    parser = argparse.ArgumentParser(description="screenshot a bt-linebot replay in headless Chromium")
    parser.add_argument("replay", type=Path)
    parser.add_argument("--time", type=float, default=None, help="sim time to show, seconds")
    parser.add_argument("-o", "--output", type=Path, required=True, help="PNG file to write")
    args = parser.parse_args(argv)
    state = screenshot(args.replay, args.output, time=args.time)
    print(f"wrote {args.output} at t = {state['time']:.2f} s (active: {state['label']})")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
