"""Sweeps: many closed-loop runs (scenario x density x seed x planner) on an executor, results that are
never lost, and reports."""
