# Figures drawn with matplotlib (Debian's python3-matplotlib): the first python3 on PATH that
# imports it. Without one the figure's test is not registered (cmake says so).
function(cogil_python_has_matplotlib result candidate)
  execute_process(COMMAND ${candidate} -c "import matplotlib" RESULT_VARIABLE status
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(COGIL_PYTHON_MATPLOTLIB NAMES python3 VALIDATOR cogil_python_has_matplotlib)
if(NOT COGIL_PYTHON_MATPLOTLIB)
  message(STATUS "no python3 with matplotlib: the figure tests are left out")
  return()
endif()
# Fig. 98: the sweep of `cogil experiment fig98`, drawn, read back and checked cell by cell.
add_test(NAME feasible_area_figure
         COMMAND ${COGIL_PYTHON_MATPLOTLIB} ${CMAKE_CURRENT_SOURCE_DIR}/check_feasible_area.py
                 --cogil $<TARGET_FILE:cogil> --work ${CMAKE_CURRENT_BINARY_DIR}/feasible_area)
set_tests_properties(feasible_area_figure PROPERTIES LABELS fast
                     ENVIRONMENT "COGIL_DATA=${PROJECT_SOURCE_DIR}/data")
# Figs 53-56 (1a), 63-64 (1b) and 73 (2): each experiment's figure data checked against the bundled
# demonstrations, drawn, and the drawing checked.
foreach(experiment 1a 1b 2)
  add_test(NAME experiment_${experiment}_figures
           COMMAND ${COGIL_PYTHON_MATPLOTLIB} ${CMAKE_CURRENT_SOURCE_DIR}/check_learning_figures.py
                   --cogil $<TARGET_FILE:cogil> --experiment ${experiment}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/experiment_${experiment})
  set_tests_properties(experiment_${experiment}_figures PROPERTIES LABELS fast
                       ENVIRONMENT "COGIL_DATA=${PROJECT_SOURCE_DIR}/data")
endforeach()
