"""Safety and performance figures of a run."""
