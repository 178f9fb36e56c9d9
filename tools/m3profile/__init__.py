"""Helpers of tools/m3-profile: instruction counts per stage of the firmware on QEMU mps2-an385."""
