# The spine goldens: the shipped walker's simulate, evaluate walk, a stability region, the fall
# data's first 1000 rows and two tiny training runs, bit for bit as the commit named in
# tests/data/spine_goldens/metadata.json printed them (tools/write_spine_goldens.py).
add_test(NAME spine_goldens
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_spine_goldens.py --exe $<TARGET_FILE:exoguard>)
set_tests_properties(spine_goldens PROPERTIES LABELS regression TIMEOUT 1800)
