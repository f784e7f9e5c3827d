# Self-contained HTML pages: escaping, inlined images, and interactive charts drawn
# by uPlot (from the npm registry; scripts/setup.sh installs it into
# build/web-tools), embedded in the library at build time so that every page stays
# one offline file.
set(TOPOCOVER_UPLOT_DIR ${CMAKE_BINARY_DIR}/web-tools/node_modules/uplot
    CACHE PATH "The uPlot npm package (scripts/setup.sh installs it)")
foreach(f dist/uPlot.iife.min.js dist/uPlot.min.css LICENSE)
  if(NOT EXISTS ${TOPOCOVER_UPLOT_DIR}/${f})
    message(FATAL_ERROR "uPlot's ${f} is not under ${TOPOCOVER_UPLOT_DIR}: run "
                        "scripts/setup.sh, which installs it from the npm registry, "
                        "or set TOPOCOVER_UPLOT_DIR")
  endif()
endforeach()
topocover_embed_text(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/chart_assets.cc
  NAMESPACE topocover::report
  NAMES kUplotJs kUplotCss kUplotLicense kChartsJs
  FILES ${TOPOCOVER_UPLOT_DIR}/dist/uPlot.iife.min.js ${TOPOCOVER_UPLOT_DIR}/dist/uPlot.min.css
        ${TOPOCOVER_UPLOT_DIR}/LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/web/charts.js
  COMMENT "Embedding uPlot and the chart renderer")

topocover_add_library(topocover_report SOURCES
  src/html.cc
  src/line_chart.cc
  src/json_path.cc
  ${CMAKE_CURRENT_BINARY_DIR}/chart_assets.cc
)
target_link_libraries(topocover_report PUBLIC topocover_core nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers fmt::fmt)
