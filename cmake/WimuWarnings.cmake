# Every warning on, for host and target alike. Third-party headers (GoogleTest, Eigen, CLI11,
# nlohmann) come in through imported targets, whose include directories are SYSTEM, so the
# warnings apply to our code only.
add_compile_options(
  -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Werror
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>
  $<$<COMPILE_LANGUAGE:CXX>:-Wold-style-cast>
)
