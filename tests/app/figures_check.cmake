# ctrlbench plot and ctrlbench html on a small suite that has every figure kind: each figure
# exists as non-empty SVG, PDF and PNG (with the PDF's and PNG's signatures and an <svg>
# element), the same bytes from a second plot, and index.html holds the provenance, the tables,
# the charts with their static figures and a section per run. --formats chooses the files.
include(${CMAKE_CURRENT_LIST_DIR}/../support/run_checked.cmake)

file(REMOVE_RECURSE ${WORK_DIR})
run(${CTRLBENCH} run ${SUITE} --out ${WORK_DIR} --quiet)
run(${CTRLBENCH} plot ${WORK_DIR}/report.json)
foreach(kind tracking virtual sliding torque)
  list(APPEND figures all-${kind})
endforeach()
list(APPEND figures bound-check)
foreach(figure IN LISTS figures)
  foreach(ext svg pdf png)
    set(file ${WORK_DIR}/figures/${figure}.${ext})
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "missing figure ${file}")
    endif()
    file(SIZE ${file} size)
    if(size LESS 1000)
      message(FATAL_ERROR "figure ${file} is only ${size} bytes")
    endif()
  endforeach()
  file(READ ${WORK_DIR}/figures/${figure}.png signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${figure}.png is not a PNG file")
  endif()
  file(READ ${WORK_DIR}/figures/${figure}.pdf signature LIMIT 5 HEX)
  if(NOT signature STREQUAL "255044462d")  # %PDF-
    message(FATAL_ERROR "${figure}.pdf is not a PDF file")
  endif()
  file(READ ${WORK_DIR}/figures/${figure}.svg svg)
  if(NOT svg MATCHES "<svg")
    message(FATAL_ERROR "${figure}.svg has no <svg> element")
  endif()
endforeach()

# The same report gives the same figure files.
run(${CTRLBENCH} plot ${WORK_DIR}/report.json --out ${WORK_DIR}/again)
foreach(figure IN LISTS figures)
  foreach(ext svg pdf png)
    file(SHA256 ${WORK_DIR}/figures/${figure}.${ext} first)
    file(SHA256 ${WORK_DIR}/again/${figure}.${ext} second)
    if(NOT first STREQUAL second)
      message(FATAL_ERROR "${figure}.${ext} differs between two plots of the same report")
    endif()
  endforeach()
endforeach()

run(${CTRLBENCH} html ${WORK_DIR}/report.json)
file(READ ${WORK_DIR}/index.html page)
foreach(expected "<h2 id=\"provenance\">Provenance</h2>" "suite_sha256"
        "<h3 id=\"table-controllers\">By controller</h3>" "<table>" "class=\"chart-data\""
        "<div class=\"static-figure\"><svg" "id=\"run-aptbc-near\"" "id=\"run-smc-far\""
        "resolved parameters")
  string(FIND "${page}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "index.html lacks ${expected}")
  endif()
endforeach()
# Offline: nothing is fetched from elsewhere.
if(page MATCHES "src=\"http|href=\"http")
  message(FATAL_ERROR "index.html refers to the network")
endif()

# --formats: only the files asked for.
run(${CTRLBENCH} plot ${WORK_DIR}/report.json --out ${WORK_DIR}/pdf_only --formats pdf)
file(GLOB written RELATIVE ${WORK_DIR}/pdf_only ${WORK_DIR}/pdf_only/*)
list(FILTER written EXCLUDE REGEX "^\\.ctrlbench\\.lock$")
list(SORT written)
foreach(file IN LISTS written)
  if(NOT file MATCHES "\\.pdf$")
    message(FATAL_ERROR "plot --formats pdf wrote ${file}")
  endif()
endforeach()
list(LENGTH written count)
list(LENGTH figures expected)
if(NOT count EQUAL expected)
  message(FATAL_ERROR "plot --formats pdf wrote ${count} files, not ${expected}: ${written}")
endif()
# Under its former name "report" (kept for scripts that use it).
execute_process(COMMAND ${CTRLBENCH} report ${WORK_DIR}/report.json --out ${WORK_DIR}/page
                RESULT_VARIABLE code ERROR_VARIABLE err)
file(READ ${WORK_DIR}/page/index.html page)
if(NOT code EQUAL 0 OR NOT page MATCHES "class=\"chart-data\"")
  message(FATAL_ERROR "report: exit ${code}, ${err}")
endif()
message(STATUS "figures in every format, --formats and the page as expected")
