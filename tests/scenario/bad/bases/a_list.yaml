# A base that is not a scenario at all.
- straight: 1
