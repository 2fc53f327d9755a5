"""One run against the hand methods and against a flight manual: the hand-method cases of a run, the
comparison, the report's case matrix, the manual's row and rules, its sheets, and the aircraft classes."""
