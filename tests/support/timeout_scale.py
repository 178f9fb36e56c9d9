"""Wall-clock bounds in tests scale with how slow the machine is (tests/support/timeout_scale.hpp
for C++): WIMU_TEST_TIMEOUT_SCALE, a positive number (default 1), multiplies every bound a test
sets on a wait. A bound only turns a hang into a failure; tests wait for a result or a
readiness signal, never for a fixed delay."""
import math
import os


def timeout_scale():
    text = os.environ.get("WIMU_TEST_TIMEOUT_SCALE", "")
    if text == "":
        return 1.0
    try:
        scale = float(text)
    except ValueError:
        scale = math.nan
    if not (math.isfinite(scale) and 0.0 < scale <= 1000.0):
        raise ValueError(f"WIMU_TEST_TIMEOUT_SCALE='{text}' is not a number in (0, 1000]")
    return scale


def scaled(bound_s):
    """`bound_s` seconds on a machine of normal speed, scaled."""
    return bound_s * timeout_scale()
