# SocketCAN on a real Linux kernel, in a QEMU VM (this machine's kernel has no AF_CAN).
# run_vm_test.sh downloads Debian's kernel (cached in the build tree), builds an initramfs
# with busybox, the CAN modules, can-utils and the test binaries, boots it and checks the
# result. It fails (never skips) when the VM cannot be built. Label `vm`.
add_executable(socketcan_roundtrip socketcan_roundtrip.cpp
               ${WIMU_SOURCE_ROOT}/hostsim/socketcan_bus.cpp)
target_include_directories(socketcan_roundtrip PRIVATE ${WIMU_SOURCE_ROOT})
target_link_libraries(socketcan_roundtrip PRIVATE wimu_can)

add_test(NAME integration.socketcan_vm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vm_test.sh
                 --work ${CMAKE_CURRENT_BINARY_DIR}/vm
                 --wimu $<TARGET_FILE:wimu>
                 --roundtrip $<TARGET_FILE:socketcan_roundtrip>)
set_tests_properties(integration.socketcan_vm PROPERTIES LABELS "vm;can" TIMEOUT 600)
