# Checks that what the code cites lives in the repository
# (docs/conventions.md, "Comments cite the project's docs"):
#   1. no file of the code rooms or of docs/ names one of the design notes
#      kept outside the repository (the vehicle, design and style notes:
#      the pattern below, spelled so that this file does not match it);
#   2. every docs/<name>.md cited there exists, and a cited section,
#      (docs/<name>.md, "Section"), is a heading of that page.
# Comments wrapped over several lines are joined before the search.
# Run as: cmake -DROOT=<source tree> -P check_doc_citations.cmake
# Prints one line per problem and fails if there is any.
if(NOT ROOT)
  message(FATAL_ERROR "check_doc_citations: pass -DROOT=<source tree>")
endif()

set(outside_notes "(DESIGN|HEXAROTOR|STYLE)[.]md")
set(rooms core env rl planners eval tests bench include examples scripts cmake docs)
# The fixture of layout.RefusesCitationsOutsideTheRepository breaks the rule
# on purpose; it is checked on its own.
set(fixture "${ROOT}/tests/layout/citation_violation/")

set(files "")
if(EXISTS "${ROOT}/CMakeLists.txt")
  list(APPEND files "${ROOT}/CMakeLists.txt")
endif()
foreach(room ${rooms})
  if(IS_DIRECTORY "${ROOT}/${room}")
    file(GLOB_RECURSE room_files LIST_DIRECTORIES false "${ROOT}/${room}/*")
    list(APPEND files ${room_files})
  endif()
endforeach()

set(problems 0)
set(checked 0)
set(citations 0)
foreach(file ${files})
  string(FIND "${file}" "${fixture}" in_fixture)
  if(in_fixture EQUAL 0)
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(RELATIVE_PATH shown "${ROOT}" "${file}")

  # 1. Notes outside the repository.
  file(STRINGS "${file}" named REGEX "${outside_notes}")
  foreach(line ${named})
    string(STRIP "${line}" line)
    message("${shown}: cites a note outside the repository: ${line}")
    math(EXPR problems "${problems} + 1")
  endforeach()

  # 2. Cited docs pages and sections. Join wrapped comments (// and #) and
  # wrapped Markdown lines so that a citation split over two lines is seen.
  # Semicolons would split CMake's lists: they travel as a placeholder.
  file(READ "${file}" text)
  string(REPLACE ";" "<semicolon>" text "${text}")
  string(REGEX REPLACE "\n[ \t]*((//|#)[ \t]*)?" " " text "${text}")
  string(REGEX MATCHALL "docs/[A-Za-z0-9_-]+[.]md(, \"[^\"]+\")?" cited "${text}")
  foreach(citation ${cited})
    math(EXPR citations "${citations} + 1")
    string(REGEX REPLACE "^(docs/[A-Za-z0-9_-]+[.]md).*" "\\1" page "${citation}")
    if(NOT EXISTS "${ROOT}/${page}")
      message("${shown}: cites ${page}, which does not exist")
      math(EXPR problems "${problems} + 1")
      continue()
    endif()
    if(citation MATCHES "\"([^\"]+)\"$")
      set(section "${CMAKE_MATCH_1}")
      file(READ "${ROOT}/${page}" page_text)
      string(REPLACE ";" "<semicolon>" page_text "\n${page_text}")
      string(REGEX MATCHALL "\n#+ [^\n]*" headings "${page_text}")
      set(found FALSE)
      foreach(heading ${headings})
        string(REGEX REPLACE "^\n#+ +" "" heading "${heading}")
        string(STRIP "${heading}" heading)
        if(heading STREQUAL section)
          set(found TRUE)
          break()
        endif()
      endforeach()
      if(NOT found)
        string(REPLACE "<semicolon>" ";" section "${section}")
        message("${shown}: cites section \"${section}\" of ${page}, which has no such heading")
        math(EXPR problems "${problems} + 1")
      endif()
    endif()
  endforeach()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_doc_citations: no files under ${ROOT}")
endif()
if(problems GREATER 0)
  message(FATAL_ERROR "check_doc_citations: ${problems} citation(s) that do not point into the repository's docs/ (${checked} files, ${citations} docs/ citations checked)")
endif()
message(STATUS "check_doc_citations: ${checked} files, ${citations} docs/ citations, all in the repository")
