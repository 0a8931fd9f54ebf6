// The key tables of the scene sections that have their own readers, in the style of the scene
// schema (scene_schema.h): one KeySpec row per numeric key with its quantity kind and range [SI],
// so that each bound is stated once and tests/core/input_bounds_test.cpp can check every one.
#pragma once

#include <span>

#include "core/scene_schema.h"

namespace sideswipe::core {

/// The numeric keys of [evidence] (evidence_section.h), one row per EvidenceKind in its order and
/// the speed prior last: each with its quantity kind and the range of its value [SI]. An item's
/// sd or half range lies in (0, hi - lo] of its row.
std::span<const KeySpec> EvidenceKeys();

/// The numbers of an [uncertainty] range (uncertainty_section.h). plus_minus and sd are in the
/// varied key's unit and bounded by the width (hi - lo) of that key's own range times the row's
/// [lo, hi]; plus_minus_percent and a correlation's rho are plain numbers. An interval's bounds
/// and a normal's mean lie in the varied key's own range.
std::span<const KeySpec> UncertaintyKeys();

}  // namespace sideswipe::core
