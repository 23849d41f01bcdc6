"""Sweeps: many closed-loop runs (scenario x density x seed x planner) on an executor, with results that
are never lost (their report is ``adrrt_sumo.report.sweep``)."""
