# Fails if the parameter table in docs/planner.md differs from the planner's parameter table
# (`ompl_kino_ro params --planner krrtstar --markdown`).
execute_process(COMMAND ${CLI} params --planner krrtstar --markdown OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ompl_kino_ro params failed: ${rc}")
endif()
file(READ ${SOURCE_DIR}/docs/planner.md doc)
set(begin_marker "<!-- generated: ompl_kino_ro params --planner krrtstar --markdown -->\n")
string(FIND "${doc}" "${begin_marker}" begin)
string(FIND "${doc}" "<!-- end generated -->" end)
if(begin EQUAL -1 OR end EQUAL -1)
  message(FATAL_ERROR "docs/planner.md: the generated parameter table's markers are missing")
endif()
string(LENGTH "${begin_marker}" marker_length)
math(EXPR begin "${begin} + ${marker_length}")
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${doc}" ${begin} ${length} documented)
if(NOT documented STREQUAL generated)
  message(FATAL_ERROR "docs/planner.md's parameter table differs from the planner's; regenerate it with\n"
                      "  ompl_kino_ro params --planner krrtstar --markdown\n--- documented:\n${documented}\n"
                      "--- generated:\n${generated}")
endif()
message(STATUS "docs/planner.md's parameter table matches the planner's")
