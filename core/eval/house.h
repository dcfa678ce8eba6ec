#pragma once

// The house being laid out (paper 000): opened by the outermost pack on a
// horizontal shape, filled by room(), connect() and window() below it, and
// finished — connections resolved to openings, walls raised, the outcome
// reported, walls, doors and windows emitted as leaves of their rooms — when
// that pack is done.

#include <vector>

#include "core/base/diagnostics.h"
#include "core/eval/run.h"
#include "core/geom/floor_plan.h"

namespace coniectura::eval::detail {

// A part of pack(){ … } or alongEdges(){ … } is exactly one shape (a rule
// call or a leaf), so its size can be measured before it is placed: compiles
// the part into `body`, or reports that it is not one shape and returns false.
bool CompileOneShape(const lang::Part &part, OpCompiler &c, const char *op, CSuccessor &body);

class House {
  public:
    geom::FloorPlan plan;
    int32_t node = -1;               // the shape-tree node of the rule whose pack opened it
    std::vector<int32_t> roomNodes;  // parallel to plan.rooms
    std::vector<glm::vec4> roomColors;
    std::vector<Connection> connections;
    std::vector<int32_t> windowAssets;  // parallel to plan.windows
    std::vector<FileLoc> windowLocs;
    std::vector<base::Diagnostic> violations;
    glm::dvec2 lot{0.0};   // the shape the house was laid out on (x, z), when it was sized
    glm::dvec2 size{0.0};  // the house's own (x, z)

    // The connections declared above a pack, each once.
    void AddConnections(const Connections &declared);
    // Moves the violations into the result and, when the house has rooms,
    // builds its plan, reports and leaves (at `loc`, the opening pack).
    void Finish(Derivation &tree, const FileLoc &loc);

  private:
    void ResolveConnections(Derivation &tree);
    void RecordOutcome(Derivation &tree, const FileLoc &loc) const;
    // The plausibility checks (house_checks.cpp): rooms below their kind's
    // minimum clear size or too elongated, reception rooms reached only
    // through service rooms, unreachable rooms, a house larger than its lot
    // — violations, and their counts as reports (house.implausible: all of
    // them and the unmet connections). Returns that total.
    int CheckPlausibility(Derivation &tree, const FileLoc &loc) const;
    void EmitLeaves(Derivation &tree, const FileLoc &loc) const;
};

}  // namespace coniectura::eval::detail
