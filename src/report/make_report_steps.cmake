# The commands of the Makefile's `report` target, read from the Makefile itself at configure
# time: what the report's "How to reproduce" lists is then what `make report` runs, from one
# place. Each recipe line that runs $(BUILD)/src/vaup becomes one C++ string literal (with the
# Makefile's default build directory, build), in order.
file(STRINGS ${VAUP_MAKEFILE} lines)
set(in_report FALSE)
set(steps "")
foreach(line IN LISTS lines)
  if(line MATCHES "^report:")
    set(in_report TRUE)
  elseif(in_report AND NOT line MATCHES "^\t")
    break()
  elseif(in_report AND line MATCHES "^\t\\$\\(BUILD\\)/src/vaup( |$)")
    string(REGEX REPLACE "^\t\\$\\(BUILD\\)/" "build/" step "${line}")
    if(step MATCHES "[\"\\\\$'`]")
      message(FATAL_ERROR "Makefile: the report target's line '${step}' needs quoting the "
                          "report cannot show as it is; keep its words plain")
    endif()
    string(APPEND steps "    \"${step}\",\n")
  endif()
endforeach()
if(steps STREQUAL "")
  message(FATAL_ERROR "Makefile: no `report:` target running $(BUILD)/src/vaup")
endif()
set(VAUP_MAKE_REPORT_STEPS "${steps}")

# The repository's public address, from one place: CITATION.cff's top-level `repository-code`
# (empty when it gives none; the report then says "a clone of this repository").
set(VAUP_CITATION ${PROJECT_SOURCE_DIR}/CITATION.cff)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VAUP_CITATION})
set(VAUP_REPOSITORY_CODE "")
file(STRINGS ${VAUP_CITATION} citation_lines REGEX "^repository-code:")
if(citation_lines)
  list(GET citation_lines 0 line)
  string(REGEX REPLACE "^repository-code:[ \t]*\"?([^\"]*)\"?[ \t]*$" "\\1" VAUP_REPOSITORY_CODE
                       "${line}")
  if(VAUP_REPOSITORY_CODE MATCHES "[\"\\\\$'` ]")
    message(FATAL_ERROR "CITATION.cff: repository-code '${VAUP_REPOSITORY_CODE}' is not a plain "
                        "address")
  endif()
endif()
