#include "studies/inputs.h"

#include <string>
#include <variant>

#include "core/eval/compile.h"
#include "core/lang/parser.h"
#include "studies/initial_shapes.h"

namespace coniectura::studies {

std::optional<std::vector<eval::InitialShape>> MakeInitialShapes(const ShapeSpec &spec,
                                                                 base::DiagnosticSink &sink) {
    std::string error;
    base::FileLoc loc = spec.loc.Valid() ? spec.loc : base::FileLoc{"<command line>", 0, 0};
    if (!spec.footprints.empty()) return LoadFootprints(spec.footprints, sink);
    std::optional<eval::InitialShape> s =
        !spec.mass.empty() ? ParseMass(spec.mass, error)
                           : ParseLot(spec.lot.empty() ? "20x12" : spec.lot, error);
    if (!s) {
        sink.Error(loc, (spec.mass.empty() ? "lot " : "mass ") + error);
        return std::nullopt;
    }
    return std::vector<eval::InitialShape>{*s};
}

namespace {

std::string Trimmed(const std::string &s) {
    size_t a = s.find_first_not_of(" \t\n");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\n") + 1 - a);
}

// The values an override can give: a literal, or each literal branch of its
// stochastic and case blocks (other branches are computed: not checked).
// A literal of an override: the value written, or (value null) a negated number.
struct Literal {
    const eval::Value *value = nullptr;
    double negated = 0;
    base::FileLoc loc;
    eval::Value Get() const { return value ? *value : eval::Value(negated); }
};
void Literals(const eval::CExpr &e, std::vector<Literal> &out) {
    using eval::ExprOp;
    switch (e.op) {
    case ExprOp::Literal: out.push_back({&e.literal, 0, e.loc}); return;
    case ExprOp::Neg:
        if (e.kids.size() == 1 && e.kids[0].op == ExprOp::Literal &&
            std::holds_alternative<double>(e.kids[0].literal))
            out.push_back({nullptr, -std::get<double>(e.kids[0].literal), e.loc});
        return;
    case ExprOp::Stochastic:
        for (const eval::CExpr &k : e.kids) Literals(k, out);
        return;
    case ExprOp::Case:
        for (size_t i = 1; i < e.kids.size(); i += 2) Literals(e.kids[i], out);
        if (!e.kids.empty()) Literals(e.kids.back(), out);
        return;
    default: return;
    }
}

// Whether an attr holds a string: its declared value is a string, or every
// branch of it is (as CityEngine's inspector types an attr by its value).
bool IsStringAttr(const eval::CAttr &a) {
    std::vector<Literal> values;
    Literals(a.init, values);
    if (values.empty()) return false;
    for (const Literal &v : values) {
        if (!v.value || !std::holds_alternative<std::string>(*v.value)) return false;
    }
    return true;
}

const eval::Value *Arg(const eval::CAnnotation &a, const std::string &key) {
    for (const auto &[k, v] : a.args) {
        if (k == key) return &v;
    }
    return nullptr;
}

// `restricted=` of an annotation; true when absent (the CGA reference's default).
bool Restricted(const eval::CAnnotation &a) {
    const eval::Value *r = Arg(a, "restricted");
    return !r || !std::holds_alternative<bool>(*r) || std::get<bool>(*r);
}

std::string Shown(const eval::Value &v) {
    return std::holds_alternative<std::string>(v) ? "\"" + std::get<std::string>(v) + "\""
                                                  : eval::ToString(v);
}

// `value` against a restricted @Enum(…) or @Range(min=…, max=…) of `attr`;
// an error at `at` when it is outside them.
void CheckAnnotations(const eval::CAttr &attr, const eval::Value &value, const base::FileLoc &at,
                      base::DiagnosticSink &sink, bool &ok) {
    for (const eval::CAnnotation &a : attr.annotations) {
        if (a.name == "Enum" && Restricted(a) && !Arg(a, "valuesAttr")) {
            std::string list;
            bool allowed = false;
            for (const auto &[k, v] : a.args) {
                if (!k.empty()) continue;
                list += (list.empty() ? "" : ", ") + Shown(v);
                allowed = allowed || v == value;
            }
            if (!allowed && !list.empty()) {
                sink.Error(at, Shown(value) + " is not a value of '" + attr.name +
                                   "': its @Enum (" + a.loc.ToString() + ") allows " + list +
                                   " (restricted=false allows others)");
                ok = false;
            }
        } else if (a.name == "Range" && Restricted(a) && std::holds_alternative<double>(value)) {
            const eval::Value *lo = Arg(a, "min"), *hi = Arg(a, "max");
            bool positional =
                a.args.size() == 2 && a.args[0].first.empty() && a.args[1].first.empty();
            if (positional) lo = &a.args[0].second, hi = &a.args[1].second;
            if (!lo || !hi || !std::holds_alternative<double>(*lo) ||
                !std::holds_alternative<double>(*hi))
                continue;
            double x = std::get<double>(value);
            if (x < std::get<double>(*lo) || x > std::get<double>(*hi)) {
                sink.Error(at, Shown(value) + " is not in the range of '" + attr.name +
                                   "': its @Range (" + a.loc.ToString() + ") is " + Shown(*lo) +
                                   " to " + Shown(*hi) + " (restricted=false allows others)");
                ok = false;
            }
        }
    }
}

}  // namespace

std::optional<std::vector<eval::AttrOverride>> CompileOverrides(const std::vector<AttrSpec> &specs,
                                                                eval::Program &program,
                                                                base::DiagnosticSink &sink) {
    std::vector<eval::AttrOverride> out;
    bool ok = true;
    for (const AttrSpec &s : specs) {
        std::string origin =
            s.loc.Valid() ? std::string(s.loc.file) : "--set " + s.name + "=" + s.expression;
        base::FileLoc at =
            s.loc.Valid() ? s.loc : base::FileLoc{base::InternFileName(origin), 1, 1};
        auto it = program.attrByName.find(s.name);
        if (it == program.attrByName.end()) {
            sink.Error(at, "the rules have no attr '" + s.name + "'");
            ok = false;
            continue;
        }
        if (program.attrs[it->second].isConst) {
            sink.Error(at, "'" + s.name + "' is a const and cannot be overridden");
            ok = false;
            continue;
        }
        // A study's string starts one column after its opening quote; the
        // command line's text is a file of one line.
        base::FileLoc textAt =
            s.loc.Valid() ? base::FileLoc{s.loc.file, s.loc.line, s.loc.col + (s.quoted ? 1 : 0)}
                          : at;
        base::DiagnosticSink local;
        lang::ExprPtr parsed = lang::ParseExpression(s.expression, textAt, local);
        std::optional<eval::CExpr> e;
        if (parsed) e = eval::CompileExpression(*parsed, program, {}, local);
        const eval::CAttr &attr = program.attrs[it->second];
        if ((!e || local.HasErrors()) && IsStringAttr(attr) &&
            (!parsed || parsed->kind == lang::Expr::Kind::Name)) {
            // `--set roofType=hip` for a string attr: the text itself, as
            // CityEngine's inspector takes it.
            eval::CExpr text;
            text.literal = Trimmed(s.expression);
            text.loc = textAt;
            e = std::move(text);
            local = base::DiagnosticSink();
        }
        for (const base::Diagnostic &d : local.All()) sink.Add(d);
        if (!e || local.HasErrors()) {
            ok = false;
            continue;
        }
        std::vector<Literal> values;
        Literals(*e, values);
        for (const Literal &v : values) {
            CheckAnnotations(attr, v.Get(), v.loc.Valid() ? v.loc : at, sink, ok);
        }
        out.push_back({it->second, std::move(*e)});
    }
    if (!ok) return std::nullopt;
    return out;
}

void WarnUnknownProperties(const std::vector<eval::InitialShape> &shapes,
                           const eval::Program &program, const std::string &footprints,
                           base::DiagnosticSink &sink) {
    for (const eval::InitialShape &s : shapes) {
        for (const auto &[name, v] : s.attrs) {
            if (!program.attrByName.count(name)) {
                sink.Warning(base::FileLoc{base::InternFileName(footprints), 0, 0},
                             "footprint '" + s.name + "': property '" + name +
                                 "' is no attr of the rules; ignored");
            }
        }
    }
}

}  // namespace coniectura::studies
