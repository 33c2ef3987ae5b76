# Fails when a committed report reads a file that git does not track, so
# that a fresh clone regenerates every committed report as it is
# (scripts/results-tables.sh; docs/suites.md, "Committed results").
#
# A report's figures are drawn by gnuplot scripts it commits beside them
# (figures/data/NAME.svg.gp for the figures/NAME.png its report.md shows),
# and each names every data file it plots: the
# cells' path.csv, tracking.csv and the report's own .dat files. Every one
# must be tracked. The report's tables read cell.json, summary.json,
# run.json, curve.csv, evals.csv, path.csv and queries/*, which .gitignore
# never leaves out of results/ (it leaves out *.bin, *.lock and the
# tracking.csv of seeds no figure draws: core/cell_files.hpp,
# kLastTrackingFigureSeed); the check makes sure of that too.
#
#   cmake -DROOT=<checkout> [-DTRACKED=<file of tracked paths>] -P check_report_inputs.cmake
#
# TRACKED stands in for `git ls-files` (the fixture has no repository of its own).
if(NOT ROOT)
  message(FATAL_ERROR "check_report_inputs: give -DROOT=<checkout>")
endif()

if(TRACKED)
  file(STRINGS "${TRACKED}" tracked)
  set(ignored_kinds "")
else()
  find_program(GIT git)
  if(NOT GIT OR NOT EXISTS "${ROOT}/.git")
    message("check_report_inputs: ${ROOT} is not a git checkout; nothing to compare with")
    return()
  endif()
  execute_process(COMMAND "${GIT}" -C "${ROOT}" ls-files results OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_report_inputs: git ls-files failed in ${ROOT}")
  endif()
  string(REPLACE "\n" ";" tracked "${listing}")
  # The files the tables read must never be ignored in results/.
  set(probes)
  foreach(file cell.json train/run.json train/curve.csv train/evals.csv train/path.csv plan/run.json plan/path.csv
               eval/summary.json queries/queries.json queries/queries.csv queries/paths.csv)
    list(APPEND probes "results/any/cells/m/s/seed-7/${file}")
  endforeach()
  execute_process(COMMAND "${GIT}" -C "${ROOT}" check-ignore --no-index ${probes} OUTPUT_VARIABLE ignored_kinds)
endif()

set(failures "")
if(ignored_kinds)
  string(STRIP "${ignored_kinds}" ignored_kinds)
  list(APPEND failures "  .gitignore leaves out files that reports read: ${ignored_kinds}\n")
endif()

# One string with every tracked path between newlines: a lookup is one FIND.
string(JOIN "\n" tracked_text ${tracked})
set(tracked_text "\n${tracked_text}\n")
# The figures a committed report shows: report.md's figures/NAME.png, drawn
# by figures/data/NAME.svg.gp beside it (a figure no report links any more
# is not read by anyone).
set(scripts "")
foreach(file ${tracked})
  if(NOT file MATCHES "^results/(.*/)?report\\.md$")
    continue()
  endif()
  get_filename_component(dir "${file}" DIRECTORY)
  file(STRINGS "${ROOT}/${file}" links REGEX "\\]\\(figures/[^)]*\\.png\\)")
  foreach(line ${links})
    string(REGEX MATCHALL "\\]\\(figures/[^)]*\\.png\\)" figures "${line}")
    foreach(figure ${figures})
      string(REGEX REPLACE "^\\]\\(figures/(.*)\\.png\\)$" "\\1" name "${figure}")
      set(script "${dir}/figures/data/${name}.svg.gp")
      string(FIND "${tracked_text}" "\n${script}\n" at)
      if(at EQUAL -1)
        list(APPEND failures "  ${file} shows figures/${name}.png, whose script ${script} git does not track\n")
      else()
        list(APPEND scripts "${script}")
      endif()
    endforeach()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES scripts)

set(checked 0)
foreach(script ${scripts})
  file(STRINGS "${ROOT}/${script}" plots REGEX "^plot ")
  foreach(line ${plots})
    string(REGEX MATCHALL "'results/[^']*'" named "${line}")
    foreach(quoted ${named})
      string(REGEX REPLACE "^'(.*)'$" "\\1" input "${quoted}")
      cmake_path(NORMAL_PATH input)  # --with's cells: results/obstacles/../paper/...
      math(EXPR checked "${checked} + 1")
      string(FIND "${tracked_text}" "\n${input}\n" at)
      if(at EQUAL -1)
        list(APPEND failures "  ${script} plots ${input}, which git does not track\n")
      endif()
    endforeach()
  endforeach()
endforeach()

list(REMOVE_DUPLICATES failures)
if(failures)
  string(JOIN "" failures ${failures})
  message(FATAL_ERROR "check_report_inputs: committed reports read files a fresh clone does not have:\n${failures}"
                      "Commit the file, or regenerate the report from the tracked files (scripts/results-tables.sh in a fresh clone).")
endif()
list(LENGTH scripts n)
message("check_report_inputs: ${n} figure scripts, ${checked} plotted files, all tracked")
