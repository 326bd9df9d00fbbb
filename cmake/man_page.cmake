# Writes arena(1) from the built program's own --help texts, so the page cannot drift from the
# options: NAME, SYNOPSIS, the top-level help, then one section per command (nested commands
# too), FILES and ENVIRONMENT. Run with -DARENA=<arena> -DOUT=<arena.1.gz> -DVERSION=<x.y.z>
# -DDATA_DIR=<share/garcia-arena>.
cmake_minimum_required(VERSION 3.22)

# Roff-escapes help text and wraps it as a no-fill block.
function(roff_block text out_var)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out_var} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

# The help of `arena <words> --help`; fails the build when the program does.
function(help_of words out_var)
  execute_process(COMMAND ${ARENA} ${words} --help OUTPUT_VARIABLE h RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man page: '${ARENA} ${words} --help' failed (${rc}): ${err}")
  endif()
  set(${out_var} "${h}" PARENT_SCOPE)
endfunction()

# The subcommand names a help text lists under "Subcommands:".
function(subcommands_of help out_var)
  set(names "")
  string(FIND "${help}" "\nSubcommands:\n" at)
  if(at GREATER_EQUAL 0)
    string(SUBSTRING "${help}" ${at} -1 block)
    string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*" found "${block}")
    foreach(f IN LISTS found)
      string(STRIP "${f}" f)
      list(APPEND names "${f}")
    endforeach()
  endif()
  set(${out_var} "${names}" PARENT_SCOPE)
endfunction()

help_of("" top)
roff_block("${top}" top_roff)
set(page ".TH ARENA 1 \"\" \"garcia-arena ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\narena \\- MuJoCo testbed for multi-robot task allocation\n")
string(APPEND page ".SH SYNOPSIS\n.B arena\n[\\fIOPTIONS\\fR] \\fICOMMAND\\fR [\\fIARGS\\fR]\n")
string(APPEND page ".SH DESCRIPTION\n${top_roff}")
string(APPEND page ".SH COMMANDS\n")
subcommands_of("${top}" commands)
foreach(c IN LISTS commands)
  help_of("${c}" h)
  roff_block("${h}" r)
  string(APPEND page ".SS arena ${c}\n${r}")
  subcommands_of("${h}" nested)
  foreach(n IN LISTS nested)
    help_of("${c};${n}" hn)
    roff_block("${hn}" rn)
    string(APPEND page ".SS arena ${c} ${n}\n${rn}")
  endforeach()
endforeach()
string(APPEND page ".SH FILES\n.TP\n.I <prefix>/${DATA_DIR}\n"
       "The robot model and arenas (models/), shipped scenarios, JSON schemas, examples and "
       "the report script, found from the program's own location: <prefix>/bin/arena.\n")
string(APPEND page ".SH ENVIRONMENT\n.TP\n.B GARCIA_MODELS_DIR\n"
       "A models directory (garcia.xml, arenas/) to read when no installed data sits beside "
       "the program.\n.TP\n.B GARCIA_REPORT_SCRIPT\nThe script arena report runs in place of "
       "the installed scripts/arena_report.py.\n")
string(APPEND page ".SH SEE ALSO\n\\fBarena \\-\\-version\\fR prints the data directory in use.\n")
get_filename_component(dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
string(REGEX REPLACE "\\.gz$" "" plain "${OUT}")
file(WRITE "${plain}" "${page}")
# gzip -n: no time stamp, so the same build writes the same bytes.
execute_process(COMMAND gzip -9nf "${plain}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "man page: gzip failed")
endif()
