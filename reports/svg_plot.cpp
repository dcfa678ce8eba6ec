#include "reports/svg_plot.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "reports/html.h"
#include "sampler/stats/intervals.h"

namespace coniectura::reports {

namespace {

// Plot geometry (SVG user units; the SVG scales to its container's width).
constexpr double kWidth = 360, kHeight = 220;
constexpr double kLeft = 46, kRight = 12, kTop = 14, kBottom = 62;
constexpr double kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;

std::string F(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", x);
    return buf;
}

// The smallest "nice" upper end of a proportion axis that holds `v`.
double NiceMax(double v) {
    // Each gives round quarter ticks: .005, .01, .02, .03, .04, .05, .1, .15, .2, .25.
    for (double c : {0.02, 0.04, 0.08, 0.12, 0.16, 0.2, 0.4, 0.6, 0.8, 1.0}) {
        if (v <= c + 1e-12) return c;
    }
    return 1.0;
}

double Y(double v, double ymax) {
    return kTop + kPlotH * (1.0 - std::clamp(v / ymax, 0.0, 1.0));
}

// The y axis: gridlines and labels at 0, ¼, ½, ¾ and 1 of `ymax`.
std::string YAxis(double ymax) {
    std::string s = "<g class=\"axis\">";
    double hundredths = ymax * 25;  // the tick step in hundredths
    int decimals = std::fabs(hundredths - std::round(hundredths)) < 1e-9 ? 2 : 3;
    for (int i = 0; i <= 4; ++i) {
        double v = ymax * i / 4.0;
        std::string y = F(Y(v, ymax));
        s += "<line class=\"grid\" x1=\"" + F(kLeft) + "\" x2=\"" + F(kLeft + kPlotW) + "\" y1=\"" +
             y + "\" y2=\"" + y + "\"/>";
        s += "<text x=\"" + F(kLeft - 5) + "\" y=\"" + y + "\" dy=\"0.32em\" text-anchor=\"end\">" +
             (v == 0 ? std::string("0") : Proportion(v, decimals)) + "</text>";
    }
    s += "<line class=\"baseline\" x1=\"" + F(kLeft) + "\" x2=\"" + F(kLeft + kPlotW) + "\" y1=\"" +
         F(kTop + kPlotH) + "\" y2=\"" + F(kTop + kPlotH) + "\"/>";
    s += "<text class=\"axis-title\" transform=\"translate(11 " + F(kTop + kPlotH / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">fraction of samples</text>";
    return s + "</g>";
}

std::string Open(const std::string &id, const std::string &title, const std::string &desc) {
    return "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + F(kWidth) +
           " " + F(kHeight) + "\" role=\"img\" aria-labelledby=\"" + Escape(id) + "-t " +
           Escape(id) + "-d\"><title id=\"" + Escape(id) + "-t\">" + Escape(title) +
           "</title><desc id=\"" + Escape(id) + "-d\">" + Escape(desc) + "</desc>";
}

// At most `max` characters (UTF-8 aware) with an ellipsis.
std::string Shorten(const std::string &s, size_t max) {
    size_t chars = 0, i = 0;
    for (; i < s.size(); ++i) {
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80 && chars++ == max) break;
    }
    return i < s.size() ? s.substr(0, i) + "…" : s;
}

}  // namespace

std::string DiscreteHistogramSvg(const std::string &id, const std::string &title,
                                 const std::vector<DiscreteBar> &bars, int64_t n) {
    double top = 0;
    bool anyDeclared = false;
    for (const DiscreteBar &b : bars) {
        top = std::max({top, b.frequency, b.wilsonHi});
        if (!std::isnan(b.declared)) top = std::max(top, b.declared), anyDeclared = true;
    }
    double ymax = NiceMax(top);
    std::string desc = "Observed frequency of each value among " + std::to_string(n) +
                       " accepted samples, with Wilson 95% intervals";
    if (anyDeclared) desc += ", beside the probability the rules declare";
    desc += ":";
    for (const DiscreteBar &b : bars) {
        desc += " " + b.value + " " + Proportion(b.frequency);
        if (!std::isnan(b.declared)) desc += " (declared " + Proportion(b.declared) + ")";
        desc += ";";
    }
    std::string s = Open(id, title, desc) + YAxis(ymax);
    const double slot = bars.empty() ? kPlotW : kPlotW / static_cast<double>(bars.size());
    const bool rotate = bars.size() > 6;
    const size_t maxChars = rotate ? 12 : std::max<size_t>(3, static_cast<size_t>(slot / 6.5));
    for (size_t i = 0; i < bars.size(); ++i) {
        const DiscreteBar &b = bars[i];
        double cx = kLeft + slot * (static_cast<double>(i) + 0.5);
        double bw = std::min(slot * 0.6, 48.0);
        double y = Y(b.frequency, ymax);
        std::string tip = b.value + ": " + std::to_string(b.count) + " of " + std::to_string(n) +
                          ", " + Proportion(b.frequency) + " [" + Proportion(b.wilsonLo) + ", " +
                          Proportion(b.wilsonHi) + "]";
        if (!std::isnan(b.declared)) tip += "; declared " + Proportion(b.declared);
        s += "<g><title>" + Escape(tip) + "</title>";
        s += "<rect class=\"bar\" x=\"" + F(cx - bw / 2) + "\" y=\"" + F(y) + "\" width=\"" +
             F(bw) + "\" height=\"" + F(kTop + kPlotH - y) + "\"/>";
        double ylo = Y(b.wilsonLo, ymax), yhi = Y(b.wilsonHi, ymax);
        s += "<path class=\"ci\" d=\"M" + F(cx) + " " + F(ylo) + "V" + F(yhi) + "M" + F(cx - 4) +
             " " + F(ylo) + "h8M" + F(cx - 4) + " " + F(yhi) + "h8\"/>";
        if (!std::isnan(b.declared)) {
            double yd = Y(b.declared, ymax), half = std::min(slot * 0.42, 30.0);
            s += "<path class=\"declared\" d=\"M" + F(cx - half) + " " + F(yd) + "H" +
                 F(cx + half) + "M" + F(cx + half) + " " + F(yd - 4) + "l4 4-4 4-4-4z\"/>";
        }
        s += "</g>";
        std::string label = Escape(Shorten(b.value, maxChars));
        double ly = kTop + kPlotH + 14;
        if (rotate) {
            s += "<text class=\"tick\" transform=\"translate(" + F(cx) + " " + F(ly - 4) +
                 ") rotate(-40)\" text-anchor=\"end\">" + label + "</text>";
        } else {
            s += "<text class=\"tick\" x=\"" + F(cx) + "\" y=\"" + F(ly) +
                 "\" text-anchor=\"middle\">" + label + "</text>";
        }
    }
    // Legend.
    double ly = kHeight - 10;
    s += "<g class=\"legend\"><rect class=\"swatch-bar\" x=\"" + F(kLeft) + "\" y=\"" + F(ly - 8) +
         "\" width=\"10\" height=\"10\"/><text x=\"" + F(kLeft + 14) + "\" y=\"" + F(ly) +
         "\">observed (95% CI)</text>";
    if (anyDeclared) {
        double lx = kLeft + 140;
        s += "<path class=\"swatch-declared\" d=\"M" + F(lx) + " " + F(ly - 3) + "h14M" +
             F(lx + 14) + " " + F(ly - 7) + "l4 4-4 4-4-4z\"/><text x=\"" + F(lx + 22) + "\" y=\"" +
             F(ly) + "\">declared by the rules</text>";
    }
    s += "</g>";
    return s + "</svg>";
}

std::string PriorPosteriorSvg(const std::string &id, const std::string &title,
                              const std::vector<DiscreteBar> &bars, int64_t n) {
    constexpr double kRow = 20, kLabel = 92, kPad = 14, kAxis = 34;
    double top = 0;
    for (const DiscreteBar &b : bars) {
        top = std::max({top, b.frequency, b.wilsonHi});
        if (!std::isnan(b.declared)) top = std::max(top, b.declared);
    }
    const double xmax = NiceMax(top);
    const double x0 = kLabel, x1 = kWidth - kPad, h = kTop + kRow * bars.size() + kAxis;
    auto X = [&](double v) { return x0 + (x1 - x0) * std::clamp(v / xmax, 0.0, 1.0); };
    std::string desc = "Declared probability (prior) and observed frequency among " +
                       std::to_string(n) + " hypotheses kept by the evidence (posterior):";
    for (const DiscreteBar &b : bars) {
        desc += " " + b.value + " " +
                (std::isnan(b.declared) ? std::string("undeclared") : Proportion(b.declared)) +
                " to " + Proportion(b.frequency) + ";";
    }
    std::string s =
        "<svg class=\"plot prior-posterior\" xmlns=\"http://www.w3.org/2000/svg\" "
        "viewBox=\"0 0 " +
        F(kWidth) + " " + F(h) + "\" role=\"img\" aria-labelledby=\"" + Escape(id) + "-t " +
        Escape(id) + "-d\"><title id=\"" + Escape(id) + "-t\">" + Escape(title) +
        "</title><desc id=\"" + Escape(id) + "-d\">" + Escape(desc) + "</desc>";
    const double axisY = kTop + kRow * bars.size();
    s += "<g class=\"axis\">";
    for (int i = 0; i <= 4; ++i) {
        double v = xmax * i / 4.0;
        s += "<line class=\"grid\" x1=\"" + F(X(v)) + "\" x2=\"" + F(X(v)) + "\" y1=\"" +
             F(kTop - 6) + "\" y2=\"" + F(axisY) + "\"/><text x=\"" + F(X(v)) + "\" y=\"" +
             F(axisY + 12) + "\" text-anchor=\"middle\">" +
             (v == 0 ? std::string("0") : Proportion(v, 2)) + "</text>";
    }
    s += "</g>";
    for (size_t i = 0; i < bars.size(); ++i) {
        const DiscreteBar &b = bars[i];
        double y = kTop + kRow * (static_cast<double>(i) + 0.5);
        std::string tip = b.value + ": declared " +
                          (std::isnan(b.declared) ? std::string("–") : Proportion(b.declared)) +
                          ", observed " + Proportion(b.frequency) + " [" + Proportion(b.wilsonLo) +
                          ", " + Proportion(b.wilsonHi) + "], " + std::to_string(b.count) + " of " +
                          std::to_string(n);
        s += "<g><title>" + Escape(tip) + "</title><text class=\"tick\" x=\"" + F(x0 - 8) +
             "\" y=\"" + F(y) + "\" dy=\"0.32em\" text-anchor=\"end\">" +
             Escape(Shorten(b.value, 13)) + "</text>";
        s += "<path class=\"ci\" d=\"M" + F(X(b.wilsonLo)) + " " + F(y) + "H" + F(X(b.wilsonHi)) +
             "\"/>";
        if (!std::isnan(b.declared)) {
            if (std::fabs(b.declared - b.frequency) >= 0.005) {
                s += "<path class=\"shift\" d=\"M" + F(X(b.declared)) + " " + F(y) + "H" +
                     F(X(b.frequency)) + "\"/>";
            }
            s += "<circle class=\"prior\" cx=\"" + F(X(b.declared)) + "\" cy=\"" + F(y) +
                 "\" r=\"4.5\"/>";
        }
        s += "<circle class=\"posterior\" cx=\"" + F(X(b.frequency)) + "\" cy=\"" + F(y) +
             "\" r=\"3.5\"/></g>";
    }
    double ly = h - 8;
    s += "<g class=\"legend\"><circle class=\"prior\" cx=\"24\" cy=\"" + F(ly - 4) +
         "\" r=\"4.5\"/><text x=\"33\" y=\"" + F(ly) +
         "\">declared (prior)</text><circle class=\"posterior\" cx=\"150\" cy=\"" + F(ly - 4) +
         "\" r=\"3.5\"/><text x=\"159\" y=\"" + F(ly) +
         "\">observed (posterior, 95% CI)</text></g>";
    return s + "</svg>";
}

Histogram BinValues(std::vector<double> values, int maxBins) {
    Histogram h;
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
        values.end());
    h.n = static_cast<int64_t>(values.size());
    maxBins = std::max(1, maxBins);
    if (values.empty()) {
        h.rule = "no values";
        return h;
    }
    std::sort(values.begin(), values.end());
    double lo = values.front(), hi = values.back();
    if (lo == hi) {
        h.lo = lo - 0.5, h.hi = hi + 0.5;
        h.counts = {h.n};
        h.rule = "all values equal: one bin";
        return h;
    }
    auto quantile = [&](double q) {
        double pos = q * static_cast<double>(values.size() - 1);
        size_t k = static_cast<size_t>(pos);
        double frac = pos - static_cast<double>(k);
        return k + 1 < values.size() ? values[k] + frac * (values[k + 1] - values[k]) : values[k];
    };
    double iqr = quantile(0.75) - quantile(0.25);
    double nd = static_cast<double>(values.size());
    int k = 0;
    if (iqr > 0) {
        double width = 2.0 * iqr / std::cbrt(nd);
        // Bounded before the cast; anything above maxBins is capped below.
        k = static_cast<int>(std::min(std::ceil((hi - lo) / width), 1e6));
        h.rule = "Freedman–Diaconis";
    } else {
        k = static_cast<int>(std::ceil(std::log2(nd))) + 1;
        h.rule = "Sturges (IQR = 0)";
    }
    int capped = std::clamp(k, 1, maxBins);
    if (capped != k) h.rule += ", capped at " + std::to_string(maxBins) + " bins";
    h.rule += ": " + std::to_string(capped) + (capped == 1 ? " bin" : " bins");
    h.lo = lo, h.hi = hi;
    h.counts.assign(static_cast<size_t>(capped), 0);
    double w = (hi - lo) / capped;
    for (double v : values) {
        size_t b = static_cast<size_t>(std::clamp(std::floor((v - lo) / w), 0.0, capped - 1.0));
        ++h.counts[b];
    }
    return h;
}

std::string ContinuousHistogramSvg(const std::string &id, const std::string &title,
                                   const Histogram &h) {
    double top = 0;
    for (int64_t c : h.counts) {
        top = std::max(top, h.n > 0 ? static_cast<double>(c) / static_cast<double>(h.n) : 0.0);
    }
    double ymax = NiceMax(top);
    std::string desc = "Histogram of " + std::to_string(h.n) + " sampled values from " +
                       Number(h.lo) + " to " + Number(h.hi) + " in " +
                       std::to_string(h.counts.size()) + " equal bins (" + h.rule + ").";
    std::string s = Open(id, title, desc) + YAxis(ymax);
    const double slot = h.counts.empty() ? kPlotW : kPlotW / static_cast<double>(h.counts.size());
    const double w = h.Width();
    for (size_t i = 0; i < h.counts.size(); ++i) {
        double f = h.n > 0 ? static_cast<double>(h.counts[i]) / static_cast<double>(h.n) : 0.0;
        double y = Y(f, ymax);
        double a = h.lo + w * static_cast<double>(i), b = a + w;
        bool last = i + 1 == h.counts.size();
        std::string tip = std::string("[") + Number(a) + ", " + Number(b) + (last ? "]" : ")") +
                          ": " + std::to_string(h.counts[i]) + " of " + std::to_string(h.n) + " (" +
                          Proportion(f) + ")";
        s += "<rect class=\"bar\" x=\"" + F(kLeft + slot * static_cast<double>(i) + 0.5) +
             "\" y=\"" + F(y) + "\" width=\"" + F(std::max(slot - 1.0, 0.5)) + "\" height=\"" +
             F(kTop + kPlotH - y) + "\"><title>" + Escape(tip) + "</title></rect>";
    }
    double ly = kTop + kPlotH + 14;
    s += "<text class=\"tick\" x=\"" + F(kLeft) + "\" y=\"" + F(ly) + "\" text-anchor=\"start\">" +
         Escape(Number(h.lo)) + "</text>";
    s += "<text class=\"tick\" x=\"" + F(kLeft + kPlotW / 2) + "\" y=\"" + F(ly) +
         "\" text-anchor=\"middle\">" + Escape(Number((h.lo + h.hi) / 2)) + "</text>";
    s += "<text class=\"tick\" x=\"" + F(kLeft + kPlotW) + "\" y=\"" + F(ly) +
         "\" text-anchor=\"end\">" + Escape(Number(h.hi)) + "</text>";
    s += "<text class=\"legend\" x=\"" + F(kLeft) + "\" y=\"" + F(kHeight - 10) + "\">" +
         Escape(h.rule) + "</text>";
    return s + "</svg>";
}

std::string SampledValuesSvg(const std::string &id, const std::string &title,
                             const std::vector<double> &values, size_t maxDistinct) {
    std::map<double, int64_t> distinct;
    int64_t n = 0;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        ++n;
        if (++distinct[v] == 1 && distinct.size() > maxDistinct) {
            return ContinuousHistogramSvg(id, title, BinValues(values));
        }
    }
    std::vector<DiscreteBar> bars;
    for (const auto &[v, count] : distinct) {
        sampler::stats::ProportionInterval w = sampler::stats::WilsonInterval(count, n);
        bars.push_back({Number(v, 6), count, w.estimate, w.lower, w.upper, NAN});
    }
    return DiscreteHistogramSvg(id, title, bars, n);
}

}  // namespace coniectura::reports
