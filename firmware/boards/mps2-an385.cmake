# The emulated Cortex-M3 image (QEMU mps2-an385): see bsp/mps2-an385/ and docs/m3-profile.md.
# The board library and the bring-up image wimu-mps2-smoke.elf come from bsp/mps2-an385.
if(NOT TARGET wimu_app)
  message(STATUS "mps2-an385: wimu_app not defined yet; only wimu-mps2-smoke.elf is built")
endif()
