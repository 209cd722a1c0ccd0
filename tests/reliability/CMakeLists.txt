# Two-rank runs killed (kill -9 of a rank, of mpirun; SIGTERM) and resumed until they
# complete; the short form of tests/reliability/fault_injection.py (docs/reliability.md).
add_test(NAME fault_injection
  COMMAND ${STRIDER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection.py --repetitions 3)
set_tests_properties(fault_injection PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)
