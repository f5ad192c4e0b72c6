# cmake -DVAUP=<binary> -DVERSION=<x.y.z> -DINCLUDE=<vaup.h2m> -DOUT=<vaup.1> -P vaup_manpage.cmake
#
# The man page of vaup, made by help2man from `vaup --help`, with a COMMANDS section holding
# the --help of every command (nested ones too: `published extract`, `slurm submit`), so the
# page documents every option the binary has. INCLUDE gets the generated sections; the static
# ones (FILES, EXIT STATUS, ...) come from vaup.h2m.in beside this script.
foreach(v VAUP VERSION INCLUDE OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "vaup_manpage.cmake: -D${v}=... is required")
  endif()
endforeach()
find_program(HELP2MAN help2man REQUIRED)

# The subcommands a --help lists: the lines of its "Subcommands:" block, "  name  description".
function(subcommands_of help out)
  string(REPLACE "\n" ";" lines "${help}")
  set(in_block OFF)
  set(names "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[A-Za-z]")
      if(line MATCHES "^SUBCOMMANDS:|^Subcommands:")
        set(in_block ON)
      else()
        set(in_block OFF)
      endif()
    elseif(in_block AND line MATCHES "^  ([a-z][a-z0-9-]*)")
      list(APPEND names "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

function(help_of words out)
  separate_arguments(args UNIX_COMMAND "${words} --help")
  execute_process(COMMAND ${VAUP} ${args} OUTPUT_VARIABLE text RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "`vaup ${words} --help` failed (${rc}): ${err}")
  endif()
  # CLI11's "Usage:" names the binary by its path; the page names it vaup.
  string(REPLACE "${VAUP}" "vaup" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# roff: a backslash is \e, a line starting with . or ' would be a request.
function(roff_verbatim text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

help_of("" top)
subcommands_of("${top}" commands)
if(NOT commands)
  message(FATAL_ERROR "vaup --help lists no subcommands:\n${top}")
endif()
set(section "[COMMANDS]\nEach command's own \\fB\\-\\-help\\fR, as the binary prints it.\n")
foreach(c IN LISTS commands)
  help_of("${c}" text)
  roff_verbatim("${text}" text)
  string(APPEND section ".SS \"vaup ${c}\"\n.nf\n${text}.fi\n")
  subcommands_of("${text}" nested)
  foreach(n IN LISTS nested)
    help_of("${c} ${n}" sub)
    roff_verbatim("${sub}" sub)
    string(APPEND section ".SS \"vaup ${c} ${n}\"\n.nf\n${sub}.fi\n")
  endforeach()
endforeach()
get_filename_component(here "${CMAKE_CURRENT_LIST_FILE}" DIRECTORY)
file(READ "${here}/vaup.h2m.in" static)
file(WRITE "${INCLUDE}" "${static}\n${section}")
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${VERSION}
          "--name=reproduce, verify and extend the vAUP thesis experiments"
          --section=1 --include=${INCLUDE} --output=${OUT} ${VAUP}
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc}): ${err}")
endif()
file(READ "${OUT}" page)
string(REPLACE "${VAUP}" "vaup" page "${page}")
file(WRITE "${OUT}" "${page}")
