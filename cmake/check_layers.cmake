# Fails when a file of the library includes a layer it may not use.
#
#   cmake -DHOCBF_SRC=<src/hocbf> [-DHOCBF_LAYERS_FILE=<src/layers.cmake>] -P check_layers.cmake
#
# Every header and source under HOCBF_SRC must belong to a layer of
# src/layers.cmake, and every #include of the library it holds must be spelled
# "hocbf/<path>" (no relative paths, which would get around the check) and
# name a file of its own layer or of a layer below it through DEPS. Each
# offence is printed as FILE:LINE: error: ..., then the script fails.
#
# It reads #include lines as the preprocessor would see them at the start of a
# line; it does not parse comments or #if blocks, so an include inside a block
# comment or #if 0 counts too (strict rather than lenient).

cmake_minimum_required(VERSION 3.18)

if(NOT HOCBF_SRC OR NOT IS_DIRECTORY "${HOCBF_SRC}")
  message(FATAL_ERROR "check_layers: HOCBF_SRC='${HOCBF_SRC}' is not a folder (expected src/hocbf)")
endif()
if(NOT HOCBF_LAYERS_FILE)
  get_filename_component(HOCBF_LAYERS_FILE "${HOCBF_SRC}/../layers.cmake" ABSOLUTE)
endif()
include("${HOCBF_LAYERS_FILE}")

set(offences 0)
# Reports one offence (WHERE: FILE:LINE) and counts it.
function(offence where what)
  message(NOTICE "${where}: error: ${what}")
  math(EXPR count "${offences} + 1")
  set(offences ${count} PARENT_SCOPE)
endfunction()

# What LAYER may include, lowest first, for the messages.
function(allowed_layers layer out)
  set(reach "")
  foreach(candidate IN LISTS HOCBF_LAYERS)
    if(candidate IN_LIST HOCBF_LAYER_${layer}_REACH)
      list(APPEND reach ${candidate})
    endif()
  endforeach()
  list(JOIN reach ", " text)
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files RELATIVE "${HOCBF_SRC}" "${HOCBF_SRC}/*")
list(SORT files)
set(include_line "(^|\n)[ \t]*#[ \t]*include[ \t]*[<\"][^\">\n]*[\">]")
set(checked 0)
foreach(file IN LISTS files)
  if(NOT file MATCHES "\\.(h|hh|hpp|hxx|c|cc|cpp|cxx|ipp|inl|tpp)$")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  set(path "${HOCBF_SRC}/${file}")
  hocbf_layer_of("${file}" layer)
  if(NOT layer)
    offence("${path}:1" "belongs to no layer (add its folder or the file to ${HOCBF_LAYERS_FILE})")
    continue()
  endif()
  file(READ "${path}" rest)
  set(line 1)
  while(TRUE)
    string(REGEX MATCH "${include_line}" match "${rest}")
    if(match STREQUAL "")
      break()
    endif()
    string(FIND "${rest}" "${match}" at)
    string(LENGTH "${match}" length)
    # The include's line: the lines before it, plus its own leading newline.
    string(SUBSTRING "${rest}" 0 ${at} before)
    string(REGEX MATCHALL "\n" newlines "${before}")
    list(LENGTH newlines n)
    math(EXPR line "${line} + ${n}")
    if(match MATCHES "^\n")
      math(EXPR line "${line} + 1")
    endif()
    math(EXPR after "${at} + ${length}")
    string(SUBSTRING "${rest}" ${after} -1 rest)

    string(REGEX REPLACE "^[\n \t]*#[ \t]*include[ \t]*" "" spelled "${match}")
    if(spelled MATCHES "^<hocbf/" OR spelled MATCHES "^\"")
      if(NOT spelled MATCHES "^[<\"]hocbf/([^\">]+)[\">]$")
        offence("${path}:${line}" "#include ${spelled}: the library's headers are included as \"hocbf/<path>\", so that the layer check sees them")
        continue()
      endif()
      set(target "${CMAKE_MATCH_1}")
      hocbf_layer_of("${target}" target_layer)
      if(NOT target_layer)
        offence("${path}:${line}" "#include ${spelled}: hocbf/${target} belongs to no layer of ${HOCBF_LAYERS_FILE}")
      elseif(NOT target_layer IN_LIST HOCBF_LAYER_${layer}_REACH)
        allowed_layers(${layer} allowed)
        offence("${path}:${line}"
                "#include ${spelled}: layer '${layer}' may not include layer '${target_layer}' (it may include: ${allowed}; src/layers.cmake, docs/architecture.md \"Layers\")")
      endif()
    endif()
  endwhile()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_layers: no header or source under ${HOCBF_SRC}")
endif()
if(offences GREATER 0)
  message(FATAL_ERROR "check_layers: ${offences} include(s) against the layers in ${HOCBF_SRC} (${checked} files checked)")
endif()
