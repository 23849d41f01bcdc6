"""Reports and plots: sweep and benchmark reports, their statistics and tables, run and route figures
(matplotlib is imported only when a plot is asked for)."""
