// The prior-versus-posterior section of report.html: for a study with
// evidence, what the evidence did to each discrete attr's distribution.

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/html.h"
#include "reports/report_internal.h"
#include "reports/svg_plot.h"

namespace coniectura::reports::detail {

std::string PriorPosteriorSection(const ReportInput &in) {
    const StudyTables &t = in.tables;
    if (t.summary.evidence.empty()) return "";
    const bool severalShapes = t.summary.initialShapes.size() > 1;
    struct Attr {
        std::string name;
        std::vector<DiscreteBar> bars;
        double shift = 0;  // total variation distance, declared to observed
    };
    std::vector<Attr> attrs;
    std::map<std::string, size_t> at;
    size_t continuous = 0;
    for (const AttrRow &a : t.attrs) {
        std::string name = severalShapes ? a.shape + "." + a.attr : a.attr;
        if (a.continuous) {
            ++continuous;
            continue;
        }
        if (std::isnan(a.declaredP)) continue;  // no prior to compare with
        auto [it, fresh] = at.emplace(name, attrs.size());
        if (fresh) attrs.push_back({name, {}, 0});
        Attr &d = attrs[it->second];
        d.bars.push_back({a.value, a.count, a.frequency, a.wilsonLo, a.wilsonHi, a.declaredP});
        d.shift += 0.5 * std::fabs(a.frequency - a.declaredP);
    }
    std::stable_sort(attrs.begin(), attrs.end(),
                     [](const Attr &a, const Attr &b) { return a.shift > b.shift; });
    std::string body =
        "<p class=\"note\">What the evidence changed: for each discrete attr with declared "
        "probabilities, the distribution the rules declare (the prior) beside the frequencies "
        "among the " +
        std::to_string(t.summary.accepted) +
        " hypotheses the evidence kept (the posterior, with Wilson 95&nbsp;% intervals), the attr "
        "most moved first. The shift is the total variation distance, half the sum of the "
        "absolute differences.";
    if (continuous > 0) {
        body +=
            " Continuous attrs: compare their histograms in <a href=\"#attrs\">Attributes</a> "
            "with their declared distributions.";
    }
    body += "</p>";
    if (attrs.empty()) {
        return "<section id=\"prior-posterior\" aria-labelledby=\"prior-posterior-h\"><h2 "
               "id=\"prior-posterior-h\">Prior and posterior</h2>" +
               body + "<p>No discrete attr declares probabilities.</p></section>\n";
    }
    body += "<div class=\"attrs\">";
    int plot = 0;
    for (const Attr &a : attrs) {
        std::string id = "prior-plot-" + std::to_string(++plot);
        body +=
            "<article class=\"attr\" aria-labelledby=\"" + id + "-h\"><h3 id=\"" + id +
            "-h\"><code>" + Escape(a.name) + "</code> <span class=\"note\">shift " +
            Proportion(a.shift) + "</span></h3>" +
            PriorPosteriorSvg(id, "Prior and posterior of " + a.name, a.bars, t.summary.accepted) +
            "</article>\n";
    }
    body += "</div>";
    return "<section id=\"prior-posterior\" aria-labelledby=\"prior-posterior-h\"><h2 "
           "id=\"prior-posterior-h\">Prior and posterior</h2>" +
           body + "</section>\n";
}

}  // namespace coniectura::reports::detail
