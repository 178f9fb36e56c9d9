# hostsim/: see docs/architecture.md
