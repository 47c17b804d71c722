# The Python module's tests (docs/python.md), one ctest test a file, run by
# the interpreter the module was built for (python/CMakeLists.txt finds one
# with numpy) with pytest when Debian's python3-pytest is there, else with
# run_plain.py. Skipped when the module is not built. In the sanitized build
# the interpreter runs with the sanitizers' runtime preloaded
# (HOCBF_PYTHON_PRELOAD, python/CMakeLists.txt) and without LeakSanitizer:
# CPython leaves its objects to the end of the process by design, every run
# would report them. tests/python/support.py takes both back off for the
# project's own programs it starts (hocbf-sim, hocbf-csv-compare), which carry
# their own runtime and check their leaks.
if(NOT HOCBF_PYTHON_FOUND)
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE hocbf_no_pytest OUTPUT_QUIET ERROR_QUIET)
foreach(python_test filter run sweep errors inputs example estimator hostile threads scenario_sources
    expression_scenarios expressions)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${python_test}.py)
  if(hocbf_no_pytest)
    set(command ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_plain.py ${file})
  else()
    set(command ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${file})
  endif()
  add_test(NAME python.${python_test} COMMAND ${command})
  set_tests_properties(python.${python_test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${HOCBF_PYTHON_MODULE_DIR};HOCBF_SOURCE_DIR=${PROJECT_SOURCE_DIR};HOCBF_BIN=$<TARGET_FILE_DIR:hocbf-sim>;HOCBF_FAIL_THREAD_START=$<TARGET_FILE:hocbf_fail_thread_start>;PYTHONDONTWRITEBYTECODE=1"
    LABELS python TIMEOUT 300)
  if(HOCBF_PYTHON_PRELOAD)
    # Appended to the caller's ASAN_OPTIONS (the last setting of a flag wins).
    set_property(TEST python.${python_test} APPEND PROPERTY ENVIRONMENT
                 "LD_PRELOAD=${HOCBF_PYTHON_PRELOAD}" "HOCBF_SANITIZER_PRELOAD=${HOCBF_PYTHON_PRELOAD}"
                 # Python objects from malloc, not from CPython's own arenas:
                 # ASan then sees a Python object used after it was freed.
                 "PYTHONMALLOC=malloc")
    set_property(TEST python.${python_test} PROPERTY ENVIRONMENT_MODIFICATION
                 "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endforeach()
