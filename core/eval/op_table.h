#pragma once

// The typed tables of what the language offers: shape operations, built-in
// functions and shape attributes, with their arities. The compiler validates
// every call against them before anything is evaluated.

#include <optional>
#include <string>
#include <string_view>

#include "core/eval/program.h"

namespace coniectura::eval {

enum class BlockKind : uint8_t { None, Split, Comp, Pack };

struct OpSignature {
    std::string_view name;
    OpId id;
    int minArgs, maxArgs;
    BlockKind block;
    std::string_view usage;  // shown in arity errors
};

struct BuiltinSignature {
    std::string_view name;
    BuiltinId id;
    int minArgs, maxArgs;
    std::string_view usage;
};

const OpSignature *FindOp(std::string_view name);
const BuiltinSignature *FindBuiltin(std::string_view name);
std::optional<ShapeAttrId> FindShapeAttr(std::string_view name);
// CGA operations Coniectura parses but does not evaluate yet.
bool IsUnsupportedOp(std::string_view name);
// "1 argument", "2 or 3 arguments", "0 to 3 arguments".
std::string ArityText(int minArgs, int maxArgs);

}  // namespace coniectura::eval
