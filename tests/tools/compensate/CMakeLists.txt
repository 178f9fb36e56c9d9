# `wimu compensate`: the datasheet example and independently derived vectors
# (tests/drivers/bmp085/derive_vectors.py), and one-line errors with a non-zero exit.
set(ds_cal "ac1=408,ac2=-72,ac3=-14383,ac4=32741,ac5=32757,ac6=23153,b1=6190,b2=4,mb=-32768,mc=-8711,md=2868")
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake)

function(compensate_case name args rc expect)
  if(rc STREQUAL "0")
    set(expect_var -DEXPECT_OUT=${expect})
  else()
    set(expect_var -DEXPECT_ERR=${expect})
  endif()
  add_test(NAME tools.compensate.${name}
           COMMAND ${CMAKE_COMMAND} -DWIMU=$<TARGET_FILE:wimu> "-DARGS=${args}"
                   -DEXPECT_RC=${rc} "${expect_var}" -P ${check})
  set_tests_properties(tools.compensate.${name} PROPERTIES LABELS "tools")
endfunction()

compensate_case(datasheet "--cal|${ds_cal}|--ut|27898|--up|23843|--oss|0" 0
                "temperature_c=15.0 pressure_pa=69964")
compensate_case(oss3 "--cal|${ds_cal}|--ut|27898|--up|190744|--oss|3" 0
                "temperature_c=15.0 pressure_pa=69963")
compensate_case(cold "--cal|${ds_cal}|--ut|23095|--up|11866|--oss|0" 0
                "temperature_c=-40.0 pressure_pa=30000")
compensate_case(hot_oss3 "--cal|${ds_cal}|--ut|37770|--up|258440|--oss|3" 0
                "temperature_c=85.0 pressure_pa=109999")
compensate_case(minus_tenths "--cal|${ds_cal}|--ut|26081|--up|23843|--oss|0" 0
                "temperature_c=-0.9 pressure_pa=67467")
compensate_case(order_and_case
  "--oss|0|--up|23843|--ut|27898|--cal|MD=2868,mc=-8711,mb=-32768,b2=4,b1=6190,ac6=23153,ac5=32757,ac4=32741,ac3=-14383,ac2=-72,ac1=408"
  0 "temperature_c=15.0 pressure_pa=69964")

string(REPLACE ",md=2868" "" cal_no_md "${ds_cal}")
compensate_case(missing_coefficient "--cal|${cal_no_md}|--ut|27898|--up|23843|--oss|0" 1
                "^wimu compensate: .*md is missing")
string(REPLACE "ac1=408" "ac1=0" cal_zero "${ds_cal}")
compensate_case(invalid_word_zero "--cal|${cal_zero}|--ut|27898|--up|23843|--oss|0" 1
                "invalid calibration word")
string(REPLACE "mc=-8711" "mc=-1" cal_ffff "${ds_cal}")
compensate_case(invalid_word_ffff "--cal|${cal_ffff}|--ut|27898|--up|23843|--oss|0" 1
                "invalid calibration word")
string(REPLACE "ac4=32741" "ac4=70000" cal_big "${ds_cal}")
compensate_case(coefficient_out_of_range "--cal|${cal_big}|--ut|27898|--up|23843|--oss|0" 1
                "ac4=70000 is outside 0..65535")
compensate_case(duplicate "--cal|${ds_cal},ac1=1|--ut|27898|--up|23843|--oss|0" 1 "given twice")
compensate_case(unknown "--cal|${ds_cal},zz=1|--ut|27898|--up|23843|--oss|0" 1 "unknown coefficient")
compensate_case(not_a_number "--cal|${ds_cal}|--ut|27x98|--up|23843|--oss|0" 1 "--ut must be an integer")
compensate_case(ut_out_of_range "--cal|${ds_cal}|--ut|65536|--up|23843|--oss|0" 1 "--ut 65536 is outside")
compensate_case(up_out_of_range "--cal|${ds_cal}|--ut|27898|--up|65536|--oss|0" 1 "--up 65536 is outside 0..65535")
compensate_case(up_out_of_range_oss3 "--cal|${ds_cal}|--ut|27898|--up|524288|--oss|3" 1 "--up 524288 is outside 0..524287")
compensate_case(oss_out_of_range "--cal|${ds_cal}|--ut|27898|--up|23843|--oss|4" 1 "--oss 4 is outside 0..3")
compensate_case(temperature_divisor_zero "--cal|${ds_cal}|--ut|20285|--up|23843|--oss|0" 1 "X1 \\+ MD is zero")
string(REPLACE "ac4=32741" "ac4=1" cal_ac4_1 "${ds_cal}")
compensate_case(pressure_divisor_zero "--cal|${cal_ac4_1}|--ut|30000|--up|23843|--oss|0" 1 "B4 is zero")
compensate_case(result_too_big "--cal|${cal_ac4_1}|--ut|27898|--up|23843|--oss|0" 1 "does not fit")
