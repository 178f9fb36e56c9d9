# dsp/: see docs/architecture.md
