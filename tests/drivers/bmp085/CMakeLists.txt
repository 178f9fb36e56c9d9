# BMP085 driver tests (host, under ASan + UBSan in preset host).
wimu_gtest(test_bmp085_compensation
  SOURCES test_compensation_vectors.cpp test_calibration.cpp
  LIBS wimu_drivers
  LABELS drivers)
