#pragma once

// Small pieces of text that messages and reports share.

#include <cstddef>
#include <string>

namespace coniectura::base {

// "1 rule", "3 rules": a count with the noun's singular or plural form.
inline std::string Plural(size_t n, const std::string &one, const std::string &many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace coniectura::base
