"""Pictures drawn after a run from its recorded trace (record, then draw): never in the step loop."""
