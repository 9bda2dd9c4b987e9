// A parameter study as one self-contained HTML page (`stripview study ... -o study.html`,
// docs/study.md): the study table, sortable by a click on a column's header; the trend plots
// (inline SVG; PNG in a build without Cairo); the small multiples of the runs' chain maps (a
// small PNG each, on one colour range). A click on a run opens it in the web viewer
// (`VIEWER?src=RUN`), two checked runs open in its compare (`?src=A&compare=B`): the runs are
// read where they are, by range requests.
//
// How to use:
//   StudyHtml h;
//   h.title = "study of 20 runs";
//   h.viewer = "../index.html";                       // the web viewer's page, from the report
//   h.runUrls = {"t600.svr", ...};                    // per row: the run, from the report (or absolute)
//   h.trends.push_back(linePlotLayout(studyTrendPlot(t, "tension", true, ""), 1000, 640));
//   h.maps = maps;                                    // study.hpp's RunMap per row, shareMapRange'd
//   std::string page = studyHtml(table, h);
//
// The page, for tools and tests: <table id="study">, a <th data-kind="file|parameter|number|
// error"> per column; a <tr data-run="URL"> per run, each cell's text the number as
// io/number_format.hpp writes it (parameters exactNumber, numbers formatValue, counts as
// integers) and its exact value in data-v (exactNumber: it reads back to the same double;
// none: no data-v, shown empty); a failed run's row has class "failed" and its error in the
// last cell. The page's script formats no number: it sorts by data-v and builds the links.
#pragma once

#include <string>
#include <vector>

#include "analysis/plot.hpp"
#include "analysis/study.hpp"

namespace stripview {

struct StudyHtml {
    std::string title = "study";
    std::string viewer = "../index.html";  // the web viewer's URL, relative to the report or absolute
    std::vector<std::string> runUrls;      // per row: the run's URL (path-encoded), relative or absolute
    std::vector<PlotLayout> trends;        // the trend plots, in order
    std::vector<RunMap> maps;              // per row (or none): the small multiples
    int mapWidth = 300, mapHeight = 210;   // each map's picture, pixels
};

// The page. Throws std::invalid_argument when runUrls (or maps, when given) do not match the rows.
std::string studyHtml(const StudyTable& t, const StudyHtml& h);

// A local path as a URL path: each byte outside A-Z a-z 0-9 - . _ ~ / as %XX.
std::string urlPathOf(const std::string& path);

}  // namespace stripview
