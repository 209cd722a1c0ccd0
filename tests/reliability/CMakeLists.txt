# Two-rank runs killed (kill -9 of a rank, of mpirun; SIGTERM) and resumed until they
# complete; the short form of tests/reliability/fault_injection.py (docs/reliability.md).
add_test(NAME fault_injection
  COMMAND ${STRIDER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection.py --repetitions 3)
set_tests_properties(fault_injection PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)

# A disk that fills mid-run (a file-size limit): one line, exit 2, nothing half-written.
add_test(NAME full_disk
  COMMAND ${STRIDER_PYTHON} -m unittest -v test_full_disk
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(full_disk PROPERTIES ENVIRONMENT "STRIDER_BIN=$<TARGET_FILE:strider>"
  TIMEOUT 900)
