#include "studies/report_input.h"

#include "reports/report.h"
#include "reports/study_tables.h"

namespace coniectura::studies {

namespace {

// The sources the rule files cite (collected by the compiler, imports included).
void CollectCitations(const eval::Program &program, std::vector<reports::Citation> &out) {
    for (const eval::Citation &c : program.citations) {
        out.push_back({c.subject, c.text, c.loc.ToString()});
    }
}

}  // namespace

std::string WriteStudyReport(const Prepared &p, const std::string &dir, const Pictures &pictures,
                             const std::vector<sampler::ComparisonRow> &comparison,
                             const nlohmann::ordered_json &provenance) {
    base::DiagnosticSink sink;
    std::optional<reports::StudyTables> tables = reports::ReadStudyTables(dir, sink);
    if (!tables) return "cannot read back the tables: " + sink.ToString();
    reports::ReportInput in;
    in.title = p.study.title.empty() ? p.study.name : p.study.title;
    in.question = p.study.question;
    in.tables = std::move(*tables);
    in.reportDir = dir;
    in.imageMode = reports::ImageMode::Link;
    in.provenance.studyFile = p.study.path;
    in.provenance.studyHash = provenance.value("study_hash", "");
    in.provenance.started = provenance.value("start", "");
    in.provenance.finished = provenance.value("end", "");
    if (provenance.contains("machine")) {
        const auto &m = provenance["machine"];
        in.provenance.machine = m.value("host", "") + ", " + std::to_string(m.value("cores", 0)) +
                                " cores, " + std::to_string(m.value("threads", 0)) + " threads";
    }
    if (provenance.contains("timings_s")) {
        for (const auto &[k, v] : provenance["timings_s"].items()) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.2f s", v.get<double>());
            in.provenance.extra.emplace_back("time to " + k, buf);
        }
    }
    auto image = [&](const std::string &rel, const std::string &caption) {
        return reports::ReportImage{dir + "/" + rel, caption, caption};
    };
    if (!pictures.contactSheet.empty()) {
        in.images.contactSheet =
            image(pictures.contactSheet, "Contact sheet of the first hypotheses");
    }
    if (!pictures.planSheet.empty()) {
        in.images.planSheet = image(pictures.planSheet,
                                    pictures.contactSheet.empty()
                                        ? "Floor plans of the first hypotheses"
                                        : "Floor plans of the same hypotheses, in the same order");
    }
    for (const auto &[caption, rel] : pictures.maps)
        in.images.frequencyMaps.push_back(image(rel, caption));
    if (!pictures.frequencyModel.empty()) {
        in.images.frequencyMaps.push_back(
            image(pictures.frequencyModel,
                  "The first hypothesis coloured by how often each element has its form (its "
                  "presence and its variant)"));
    }
    in.browser = pictures.browser;
    CollectCitations(p.program, in.citations);
    if (!comparison.empty()) {
        reports::Comparison c;
        c.studyA = p.study.name;
        c.studyB = p.study.compare;
        c.rows = comparison;
        in.comparison = std::move(c);
    }
    for (const char *f :
         {"samples.csv", "elements.csv", "labels.csv", "choices.csv", "attrs.csv", "reports.csv",
          "gof.csv", "failures.csv", "summary.json", "provenance.json"}) {
        in.files.push_back({f, "table"});
    }
    if (!pictures.frequencyExr.empty())
        in.files.push_back({pictures.frequencyExr, "frequency maps (EXR)"});
    for (const auto &[what, rel] : pictures.exports) in.files.push_back({rel, what});
    return reports::WriteReport(in, dir + "/report.html");
}

}  // namespace coniectura::studies
