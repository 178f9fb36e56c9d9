#!/usr/bin/env python3
"""Independent derivation of the BMP085 test vectors in test_compensation_vectors.cpp.

The datasheet's (rev 1.3, figure 4) integer algorithm written again, from the datasheet, with
Python's unbounded integers: C's truncating division is written out (c_div), `>>` of a negative
number is Python's floor shift (= C's arithmetic shift), and the datasheet's unsigned long steps
are reduced modulo 2^32. It shares no code with drivers/. Run it to print the vectors:
    python3 tests/drivers/bmp085/derive_vectors.py
"""

M32 = 1 << 32


def c_div(a, b):
    """C integer division: truncates toward zero."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def compensate(cal, ut, up, oss):
    ac1, ac2, ac3, ac4, ac5, ac6, b1, b2, mb, mc, md = cal
    x1 = ((ut - ac6) * ac5) >> 15
    if x1 + md == 0:
        return ("temperature_divisor_zero", None, None)
    x2 = c_div(mc * 2 ** 11, x1 + md)
    b5 = x1 + x2
    t = (b5 + 8) >> 4
    b6 = b5 - 4000
    x1 = (b2 * ((b6 * b6) >> 12)) >> 11
    x2 = (ac2 * b6) >> 11
    x3 = x1 + x2
    b3 = c_div((ac1 * 4 + x3) * 2 ** oss + 2, 4)
    x1 = (ac3 * b6) >> 13
    x2 = (b1 * ((b6 * b6) >> 12)) >> 16
    x3 = ((x1 + x2) + 2) >> 2
    b4 = ((ac4 * ((x3 + 32768) % M32)) % M32) >> 15
    if b4 == 0:
        return ("pressure_divisor_zero", t, None)
    b7 = (((up - b3) % M32) * (50000 >> oss)) % M32
    p = (b7 * 2) // b4 if b7 < 0x80000000 else ((b7 // b4) * 2) % M32
    x1 = (p >> 8) * (p >> 8)
    x1 = (x1 * 3038) >> 16
    x2 = (-7357 * p) >> 16
    p = p + ((x1 + x2 + 3791) >> 4)
    return ("ok", t, p)


DATASHEET = (408, -72, -14383, 32741, 32757, 23153, 6190, 4, -32768, -8711, 2868)

if __name__ == "__main__":
    print("datasheet", compensate(DATASHEET, 27898, 23843, 0))
    for label, cal, ut, up, oss in [
        ("oss3 datasheet cal", DATASHEET, 27898, 23843 << 3, 3),
        ("oss1", DATASHEET, 27898, 47686 + 1, 1),
        ("oss2", DATASHEET, 27898, 95372 + 3, 2),
        ("cold", DATASHEET, 20600, 40000, 0),
        ("hot", DATASHEET, 35000, 40000, 0),
        ("hot oss3", DATASHEET, 35000, 400000, 3),
        ("cold oss3", DATASHEET, 20600, 300000, 3),
    ]:
        print(label, ut, up, oss, compensate(cal, ut, up, oss))
    zeros = [ut for ut in range(65536)
             if compensate(DATASHEET, ut, 0, 0)[0] == "temperature_divisor_zero"]
    print("UT with X1+MD == 0 (datasheet cal):", zeros)

    # Known-bug vectors (test_known_bugs.cpp).
    def b6_of(cal, ut):
        ac1, ac2, ac3, ac4, ac5, ac6, b1, b2, mb, mc, md = cal
        x1 = ((ut - ac6) * ac5) >> 15
        return x1 + c_div(mc * 2 ** 11, x1 + md) - 4000
    for ut in (23095, 37770):
        b6 = b6_of(DATASHEET, ut)
        print("B1*B6*B6 at ut", ut, "=", DATASHEET[6] * b6 * b6, "> 2^31-1:",
              DATASHEET[6] * b6 * b6 > 2 ** 31 - 1)
    print("UT as unsigned", [(ut, compensate(DATASHEET, ut, 30000, 0)) for ut in (32767, 32768, 0x9000)])
    for ut, up, oss in ((27898, 50000, 0), (27898, 400000, 3)):
        b6 = b6_of(DATASHEET, ut)
        ac1, ac2 = DATASHEET[0], DATASHEET[1]
        x3 = ((DATASHEET[7] * ((b6 * b6) >> 12)) >> 11) + ((ac2 * b6) >> 11)
        b3 = c_div((ac1 * 4 + x3) * 2 ** oss + 2, 4)
        b7 = ((up - b3) % M32) * (50000 >> oss) % M32
        print("B7 >= 2^31 branch", ut, up, oss, "B3", b3, "B7", b7, b7 >= 2 ** 31,
              compensate(DATASHEET, ut, up, oss))
    small_ac1 = (10,) + DATASHEET[1:]
    for oss in (1, 3):
        ut = 37770
        b6 = b6_of(small_ac1, ut)
        x3 = ((small_ac1[7] * ((b6 * b6) >> 12)) >> 11) + ((small_ac1[1] * b6) >> 11)
        print("AC1=10: AC1*4+X3 =", 10 * 4 + x3, "oss", oss, compensate(small_ac1, ut, 200000 >> (3 - oss), oss))
