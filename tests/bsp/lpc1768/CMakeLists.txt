# LPC1768 driver suites: each driver against a simulated register block (host).
wimu_add_subdirectories()
