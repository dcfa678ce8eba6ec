#pragma once

// The report's interactive hypothesis browser: a three.js view of a bounded
// number of hypotheses (the contact sheet's, and the most and least typical
// and the modal one), each orbited alone, stepped through in sample order or
// by any attr or typicality, coloured by label, by each element's frequency
// or by the rules' colours; clicking an element shows its key, label,
// frequency with its Wilson interval, the rule that made it and its sources;
// a filter keeps the hypotheses whose attr has a chosen value.
//
// The geometry is given here as plain meshes (the report sees results, not
// rules): each distinct element form once, shared by every hypothesis that
// has it, quantised to 16 bits per coordinate over the hypotheses' bounds.
// three.js is inlined from the bundle tools/node/three-bundle.mjs makes
// (scripts/node-tools.sh); without it the section says so in place of the
// browser. Nothing loads from the network.

#include <cstdint>
#include <string>
#include <vector>

namespace coniectura::reports {

// The triangles of one element form, in world coordinates (metres, y up).
struct BrowserMesh {
    std::vector<float> positions;   // x, y, z per vertex
    std::vector<uint32_t> indices;  // three per triangle, into this mesh's vertices
};

// One element as one or more hypotheses have it.
struct BrowserElement {
    std::string key;            // as elements.csv names it ("Shape:" prefix with several shapes)
    std::string label;          // its rule name
    std::string ruleLoc;        // file:line:col of the rule that made it
    uint32_t color = 0xffffff;  // the rules' colour, 0xRRGGBB (sRGB)
    uint32_t mesh = 0;          // index into HypothesisBrowserData::meshes
};

struct BrowserHypothesis {
    int64_t sample = 0;              // its index in samples.csv (attr values come from there)
    double logProbability = 0;       // typicality (sampler/typicality.h); NaN when unknown
    std::vector<std::string> roles;  // "most typical", "least typical", "modal", …
    std::vector<uint32_t> elements;  // indices into HypothesisBrowserData::elements
};

struct HypothesisBrowserData {
    std::vector<BrowserMesh> meshes;
    std::vector<BrowserElement> elements;
    std::vector<BrowserHypothesis> hypotheses;  // in the order the browser first shows them
    std::string sortAttr;                       // the study's sort (an attr, "typicality" or "")
    // Why not every hypothesis asked for is here (the size budget), or "".
    std::string note;
};

// The three.js bundle the browser inlines: $CONIECTURA_THREE_BUNDLE, else
// tools/node/node_modules/.coniectura/three-browser.js of the source tree.
std::string ThreeBundlePath();

}  // namespace coniectura::reports
