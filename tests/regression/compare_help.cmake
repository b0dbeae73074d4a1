# The committed parameter reference must equal what the code generates (`pdimpact help`).
# Regenerate with: pdimpact help > docs/parameters.md
execute_process(COMMAND ${EXE} help OUTPUT_VARIABLE generated RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pdimpact help failed: ${status}")
endif()
file(READ ${REFERENCE} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "docs/parameters.md is out of date: run 'pdimpact help > docs/parameters.md'")
endif()
