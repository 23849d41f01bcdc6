"""Safety and performance figures of a run: collision checks, gap and TTC, the recorder that fills the
run's summary, and the summary itself."""
