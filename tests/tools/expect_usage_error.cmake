# Runs COMMAND (a ;-list), requires exit status 2 (a bad command line) and output with the message EXPECT and
# the program's help ("Usage:").
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${rc}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "output does not match '${EXPECT}'")
endif()
if(NOT "${out}${err}" MATCHES "Usage: ")
  message(FATAL_ERROR "the help is not printed")
endif()
