#pragma once
// An MJCF file and the files it includes, made ready for MuJoCo's compiler without the asset
// files armcap never needs (meshes, textures, height fields, skins), without the attributes
// MuJoCo 2.2 does not know and armcap does not read, and without what would make the compiled
// model large for nothing (a texture's or height field's size, <size>'s simulation buffers).
// Every edit keeps the text's line breaks, so MuJoCo's messages name the lines of the user's own
// file.

#include <map>
#include <set>
#include <string>
#include <vector>

namespace armcap::detail {

/// Stands in every replaced mesh's vertices for the edge of a small tetrahedron (m): the file is
/// compiled with two different edges, and a body whose mass or inertia changes between them
/// would take its inertia from meshes (mjcf_file.cpp).
inline constexpr const char* kMeshEdgeToken = "<edge>";

struct MjcfSource {
  std::string path;      // where it was read from
  std::string vfs_name;  // the name MuJoCo looks it up by: the file name without its folders
  std::string text;      // edited; kMeshEdgeToken where a mesh's size goes
};

/// Where an element of the source files is: its file, and "line L, column C, <kind name="N">".
struct MjcfPlace {
  std::string file, where;
};

struct MjcfSources {
  std::vector<MjcfSource> files;  // the model file first, then its includes
  /// Every named element's place, by "kind name" ("body link1", "joint shoulder"), so that a
  /// value MuJoCo compiled is reported where the user wrote it (mjcf_numbers.hpp).
  std::map<std::string, MjcfPlace> places;
  int mesh_files = 0, texture_files = 0, height_field_files = 0, skins = 0;
  /// "element attribute" for each newer attribute taken out, e.g. "position dampratio".
  std::set<std::string> dropped;
  /// Whether autolimits="true" was set, as MuJoCo 2.3 and later have it by default.
  bool autolimits = false;
};

/// The largest number of files an MJCF may include (MuJoCo's virtual file system holds 2000).
inline constexpr std::size_t kMaxMjcfIncludes = 200;
/// The most elements taken over all the files: an arm has a few hundred (Menagerie's SO-ARM100
/// 120), and MuJoCo's compiled model grows with each, so that a file of a million bodies would
/// take gigabytes.
inline constexpr std::size_t kMaxMjcfElements = 50000;

/// The model file `path` (its `text` already read) and every file its <include> elements name,
/// relative to the model file's folder, read and edited. Throws InputError naming the file and
/// line: XML that is not well-formed, a root other than <mujoco>, an include that is absent,
/// included twice or shares its file name with another, an element naming a file armcap does not
/// replace, a <composite> (MuJoCo's generated grids, ropes and cloth), more than kMaxMjcfElements
/// elements.
MjcfSources mjcf_sources(const std::string& path, const std::string& text);

/// Whether `text` is an MJCF document: its first element is <mujoco>.
bool has_mujoco_root(const std::string& text);

}  // namespace armcap::detail
