#pragma once

// The report's "Hypothesis browser" section (reports/browser.h); internal to
// reports/.

#include <string>

#include "reports/report_internal.h"

namespace coniectura::reports::detail {

// The whole <section id="browser">: the controls, the canvas, the data, the
// three.js bundle and the browser's script; a note in place of the browser
// when three.js is not installed. "" when the input has no browser data.
std::string BrowserSection(const ReportInput &in, const CitationIndex &cites);

// Whether BrowserSection shows anything (for the table of contents).
bool HasBrowser(const ReportInput &in);

// The browser's script (reports/browser_assets/hypothesis_browser.js),
// embedded by the build.
extern const char *const kBrowserScript;

}  // namespace coniectura::reports::detail
