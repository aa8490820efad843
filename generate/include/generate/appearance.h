// What an object looks like beyond its model: colour and material words as RGB tints, and
// the categories whose height is functional (a table top, a seat, a bed).
//
// When no model of the library has the colour or material a description asks for, the best
// model is tinted: its materials take the word's colour (keeping their light and dark
// variation), in the GLB and in the preview, and the scene records the tint, so that what
// the scene claims is what it shows. Colours come from the vocabulary the import names
// colours with (data/colours.tsv), so a tinted "green" is named green again.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "kb/taxonomy.h"

namespace generate {

/// The reference RGB (sRGB in [0, 1]) of a colour word of data/colours.tsv (its first line),
/// or nullopt for a word the vocabulary lacks or an unreadable file.
std::optional<std::array<double, 3>> colourRgb(const std::string& word);

/// The colour word a viewer would give an sRGB colour (each in [0, 1]): the word of the
/// nearest reference point of data/colours.tsv in CIELAB (D65), "" when the vocabulary cannot
/// be read. For a tint this names what the tinted model shows, whatever the scene claims.
std::string colourWordOf(const std::array<double, 3>& rgb);

/// A typical colour of a material word (wood, metal, glass, stone, leather, fabric, plastic,
/// ceramic, wicker, paper), or nullopt.
std::optional<std::array<double, 3>> materialRgb(const std::string& word);

/// True for categories whose height serves a use and is kept when their size changes:
/// tables, desks, counters, seats, beds, kitchen and bathroom fixtures of standard height, and
/// the thickness of rugs and mats (a bigger rug is no thicker).
bool functionalHeight(const std::string& category, const kb::Taxonomy& taxonomy);

}  // namespace generate
