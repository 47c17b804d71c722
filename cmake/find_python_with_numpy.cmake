# Python_EXECUTABLE for the Python module and its tests: an interpreter that
# can import numpy. The python3 first on PATH may be a separate install
# (pyenv, conda, a venv) that does not see Debian's python3-* packages, so
# Debian's /usr/bin/python3 is tried before it, as scripts/find_python.sh
# does for the plot scripts. -DPython_EXECUTABLE=... or $HOCBF_PYTHON choose
# another. Sets HOCBF_PYTHON_WHY when none is found.
function(hocbf_find_python_with_numpy)
  if(Python_EXECUTABLE)
    set(candidates "${Python_EXECUTABLE}")
  else()
    set(candidates "")
    if(DEFINED ENV{HOCBF_PYTHON})
      list(APPEND candidates "$ENV{HOCBF_PYTHON}")
    endif()
    list(APPEND candidates /usr/bin/python3)
    find_program(hocbf_path_python3 NAMES python3 NO_CACHE)
    if(hocbf_path_python3)
      list(APPEND candidates "${hocbf_path_python3}")
    endif()
  endif()
  set(tried "")
  foreach(candidate IN LISTS candidates)
    if(NOT EXISTS "${candidate}")
      list(APPEND tried "${candidate} (not found)")
      continue()
    endif()
    execute_process(COMMAND "${candidate}" -c "import numpy"
                    RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
    if(status EQUAL 0)
      set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "Python with numpy, for the module hocbf")
      set(HOCBF_PYTHON_WHY "" PARENT_SCOPE)
      return()
    endif()
    list(APPEND tried "${candidate} (cannot import numpy)")
  endforeach()
  list(JOIN tried "; " tried)
  set(HOCBF_PYTHON_WHY "no Python interpreter with numpy (tried: ${tried})" PARENT_SCOPE)
endfunction()
