"""Reports and plots (matplotlib is imported only when a plot is asked for)."""
