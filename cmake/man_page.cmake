# Writes the man page valgus.1 from docs/valgus.1.in and the --help text of
# every subcommand, so that the page lists exactly the options the command
# has, with their defaults, and cannot fall out of step with it.
# Usage: cmake -DVALGUS=path/to/valgus -DIN=docs/valgus.1.in -DOUT=valgus.1 -DVERSION=x.y -P man_page.cmake
function(help_of words out)
  execute_process(COMMAND ${VALGUS} ${words} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "valgus ${words} --help failed (${rc})")
  endif()
  # CLI11 names the program by its path in the build tree.
  string(REPLACE "${VALGUS}" "valgus" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The subcommand names listed under "Subcommands:".
function(subcommands_of text out)
  set(names "")
  string(FIND "${text}" "Subcommands:" at)
  if(at GREATER -1)
    string(SUBSTRING "${text}" ${at} -1 tail)
    string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*" found "${tail}")
    foreach(f ${found})
      string(STRIP "${f}" f)
      list(APPEND names ${f})
    endforeach()
  endif()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

# The help text as a literal roff block: backslashes and hyphens escaped,
# a line starting with . or ' protected.
function(roff_literal text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" text "\n${text}")
  set(${out} ".nf${text}.fi\n" PARENT_SCOPE)
endfunction()

set(SUBCOMMANDS "")
help_of("" top)
subcommands_of("${top}" names)
foreach(name ${names})
  help_of("${name}" text)
  subcommands_of("${text}" inner)
  roff_literal("${text}" block)
  string(APPEND SUBCOMMANDS ".SS \"valgus ${name}\"\n${block}")
  foreach(sub ${inner})
    help_of("${name};${sub}" text)
    roff_literal("${text}" block)
    string(APPEND SUBCOMMANDS ".SS \"valgus ${name} ${sub}\"\n${block}")
  endforeach()
endforeach()
configure_file(${IN} ${OUT} @ONLY)
