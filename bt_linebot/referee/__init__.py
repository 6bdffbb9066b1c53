"""The referee: judges a run from ground truth, one criterion record at a time."""
