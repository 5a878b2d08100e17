// MJCF text edits by start tag: each element that names an asset file gets the same asset
// without it, each attribute newer than MuJoCo 2.2 goes, and nothing else changes.

#include "io/mjcf_text.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <string_view>

#include "armcap/core/error.hpp"
#include "io/input_file.hpp"
#include "io/xml_checks.hpp"

namespace armcap::detail {

namespace {

struct TagAttribute {
  std::string name, value;
  std::size_t begin, end;  // the bytes of ` name="value"`, leading space included
};

struct StartTag {
  std::string name;
  std::size_t begin, name_end, end;  // '<', just past the name, just past '>'
  bool self_closing;
  std::vector<TagAttribute> attributes;

  const TagAttribute* find(std::string_view attribute) const {
    for (const TagAttribute& a : attributes)
      if (a.name == attribute) return &a;
    return nullptr;
  }
};

bool is_name_character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
         c == '.' || static_cast<unsigned char>(c) >= 0x80;
}

// The start tags of a well-formed document, in order (comments, CDATA, processing instructions,
// the document type and end tags skipped), the first `most` of them.
std::vector<StartTag> start_tags(const std::string& text,
                                 std::size_t most = std::numeric_limits<std::size_t>::max()) {
  std::vector<StartTag> tags;
  const auto skip_past = [&](std::size_t from, std::string_view end) {
    const std::size_t at = text.find(end, from);
    return at == std::string::npos ? text.size() : at + end.size();
  };
  for (std::size_t i = text.find('<'); i < text.size() && tags.size() < most;
       i = text.find('<', i)) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = skip_past(i + 4, "-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_past(i + 9, "]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      i = skip_past(i + 2, "?>");
    } else if (text.compare(i, 2, "<!") == 0 || text.compare(i, 2, "</") == 0) {
      i = skip_past(i + 2, ">");
    } else {
      StartTag tag{"", i, i + 1, i + 1, false, {}};
      std::size_t k = i + 1;
      while (k < text.size() && is_name_character(text[k])) ++k;
      tag.name = text.substr(i + 1, k - i - 1);
      tag.name_end = k;
      while (k < text.size()) {
        const std::size_t before = k;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k >= text.size()) break;
        if (text[k] == '>' || text.compare(k, 2, "/>") == 0) {
          tag.self_closing = text[k] == '/';
          k += tag.self_closing ? 2 : 1;
          break;
        }
        const std::size_t name_begin = k;
        while (k < text.size() && is_name_character(text[k])) ++k;
        const std::string name = text.substr(name_begin, k - name_begin);
        k = text.find_first_of("\"'", k);
        if (k == std::string::npos) break;
        const char quote = text[k];
        const std::size_t value_end = text.find(quote, k + 1);
        if (value_end == std::string::npos) break;
        tag.attributes.push_back(
            {name, text.substr(k + 1, value_end - k - 1), before, value_end + 1});
        k = value_end + 1;
      }
      tag.end = k;
      tags.push_back(std::move(tag));
      i = k;
    }
  }
  return tags;
}

struct Edit {
  std::size_t begin, end;
  std::string replacement;
};

// The line breaks of text[begin, end): what a removal leaves, so that lines keep their numbers.
std::string line_breaks(const std::string& text, std::size_t begin, std::size_t end) {
  return std::string(
      static_cast<std::size_t>(std::count(text.begin() + static_cast<long>(begin),
                                          text.begin() + static_cast<long>(end), '\n')),
      '\n');
}

// Applied from the back, so that each edit's offsets still hold. Where a removal and an insertion
// start at one offset (an element's first attribute removed, attributes added after its name),
// the removal goes first, or it would remove what was just inserted: the order of equal starts
// must not be left to std::sort, which keeps it only for short lists.
std::string applied(std::string text, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.begin != b.begin ? a.begin > b.begin : a.end > b.end;
  });
  for (const Edit& e : edits) text.replace(e.begin, e.end - e.begin, e.replacement);
  return text;
}

// Attributes of MuJoCo releases after 2.2 that Menagerie's files use and armcap does not read
// (a position servo's damping ratio and velocity gain, a control range taken from the joint's,
// the integrator, a camera's resolution).
struct NewerAttribute {
  std::string_view elements;  // space-separated element names
  std::string_view attribute;
  std::string_view value;  // only with this value; empty: any
};
constexpr std::string_view kActuatorElements =
    " general motor position velocity intvelocity damper cylinder muscle adhesion ";
constexpr NewerAttribute kNewerAttributes[] = {
    {kActuatorElements, "dampratio", ""},
    {kActuatorElements, "inheritrange", ""},
    {kActuatorElements, "actearly", ""},
    {" joint ", "actuatorfrcrange", ""},
    {" joint ", "actuatorfrclimited", ""},
    {" joint ", "actuatorgravcomp", ""},
    {" option ", "integrator", "implicitfast"},
    // A position servo's velocity gain (MuJoCo 3.0) and a camera's sensor size (3.1).
    {" position ", "kv", ""},
    {" camera ", "resolution", ""},
};

bool is_newer(const StartTag& tag, const TagAttribute& a) {
  for (const NewerAttribute& n : kNewerAttributes)
    if (n.attribute == a.name && (n.value.empty() || n.value == a.value) &&
        n.elements.find(" " + tag.name + " ") != std::string_view::npos)
      return true;
  return false;
}

constexpr std::string_view kTextureFiles[] = {"file",     "fileright", "fileleft", "fileup",
                                              "filedown", "filefront", "fileback"};

std::string file_stem(const std::string& file) {
  return std::filesystem::path(file).stem().string();
}

class SourceReader {
 public:
  explicit SourceReader(const std::string& model_path)
      : folder_(std::filesystem::path(model_path).parent_path()) {
    included_.emplace(std::filesystem::path(model_path).filename().string(),
                      std::filesystem::path(model_path).lexically_normal().string());
  }

  void read(const std::string& path, const std::string& vfs_name, const std::string& text) {
    // Well-formed XML with a <mujoco> root, by the same checks as a URDF's.
    TiXmlDocument doc;
    parse_xml_document(path, text, "an MJCF file", "mujoco", doc);
    const std::size_t slot = out_.files.size();
    out_.files.push_back({path, vfs_name, ""});
    std::vector<Edit> edits;
    const std::vector<StartTag> tags = start_tags(text);
    elements_ += tags.size();
    if (elements_ > kMaxMjcfElements)
      throw InputError(path, "",
                       "more than " + std::to_string(kMaxMjcfElements) +
                           " elements (with its includes); an arm has a few hundred");
    LineCursor lines(text);
    for (const StartTag& tag : tags) {
      const std::string where = lines.at(tag.begin) + ", <" + tag.name + ">";
      if (const TagAttribute* name = tag.find("name"))
        out_.places.emplace(tag.name + " " + name->value,
                            MjcfPlace{path, where.substr(0, where.size() - 1) +
                                                " name=" + quoted_value(name->value) + ">"});
      const auto drop = [&](const TagAttribute& a) {
        edits.push_back({a.begin, a.end, line_breaks(text, a.begin, a.end)});
      };
      const auto add = [&](const std::string& attributes) {
        edits.push_back({tag.name_end, tag.name_end, attributes});
      };
      for (const TagAttribute& a : tag.attributes)
        if (is_newer(tag, a)) {
          drop(a);
          out_.dropped.insert(tag.name + " " + a.name);
        }
      if (tag.name == "include") {
        include(path, where, tag);
        continue;
      }
      if (tag.name == "mesh" && tag.find("file")) {
        const TagAttribute& file = *tag.find("file");
        drop(file);
        for (const TagAttribute& a : tag.attributes)
          if (a.name == "vertex" || a.name == "face" || a.name == "normal" || a.name == "texcoord")
            drop(a);
        std::string edge = kMeshEdgeToken;
        add(" vertex=\"0 0 0 " + edge + " 0 0 0 " + edge + " 0 0 0 " + edge + "\"" +
            (tag.find("name") ? "" : " name=\"" + file_stem(file.value) + "\""));
        ++out_.mesh_files;
      } else if (tag.name == "texture") {
        // Every texture a 2×2 flat one: from a file or built in at any size, it is only drawn.
        const TagAttribute* named = nullptr;
        for (const TagAttribute& a : tag.attributes) {
          const bool file = std::find(std::begin(kTextureFiles), std::end(kTextureFiles), a.name) !=
                            std::end(kTextureFiles);
          if (file && !named) named = &a;
          if (file || a.name == "builtin" || a.name == "width" || a.name == "height" ||
              a.name == "gridsize" || a.name == "gridlayout")
            drop(a);
        }
        add(std::string(" builtin=\"flat\" width=\"2\" height=\"2\"") +
            (tag.find("name") || !named ? "" : " name=\"" + file_stem(named->value) + "\""));
        if (named) ++out_.texture_files;
      } else if (tag.name == "hfield") {
        // Every height field 2×2 and flat: it only shapes contacts.
        if (tag.find("file")) ++out_.height_field_files;
        for (const TagAttribute& a : tag.attributes)
          if (a.name == "file" || a.name == "nrow" || a.name == "ncol" || a.name == "elevation")
            drop(a);
        add(" nrow=\"2\" ncol=\"2\"");
      } else if (tag.name == "size") {
        // Buffers for simulating and user fields, sized automatically without it.
        for (const TagAttribute& a : tag.attributes) drop(a);
      } else if (tag.name == "composite") {
        throw InputError(path, where,
                         "armcap reads no composite objects (MuJoCo's generated grids, ropes and "
                         "cloth); an arm is bodies and joints");
      } else if (tag.name == "skin" && tag.find("file")) {
        // A skin is only drawn; nothing refers to it.
        if (!tag.self_closing)
          throw InputError(path, where, "a skin with a file and children; armcap reads no skin");
        edits.push_back({tag.begin, tag.end, line_breaks(text, tag.begin, tag.end)});
        ++out_.skins;
      } else if (tag.find("file")) {
        throw InputError(path, where,
                         "names the file " + quoted_value(tag.find("file")->value) +
                             ", which armcap does not know how to do without");
      }
    }
    // MuJoCo 2.3 made autolimits="true" the default (a range limits its joint), and Menagerie's
    // files rely on it; MuJoCo 2.2 refuses a range without limited="true". A model file that
    // does not say turns it on, on the root's line.
    if (slot == 0) {
      const bool says = std::any_of(tags.begin(), tags.end(), [](const StartTag& t) {
        return t.name == "compiler" && t.find("autolimits");
      });
      if (!says && !tags.empty()) {
        edits.push_back({tags.front().end, tags.front().end, "<compiler autolimits=\"true\"/>"});
        out_.autolimits = true;
      }
    }
    out_.files[slot].text = applied(text, edits);
  }

  MjcfSources take() { return std::move(out_); }

 private:
  void include(const std::string& from, const std::string& where, const StartTag& tag) {
    const TagAttribute* file = tag.find("file");
    if (!file || file->value.empty())
      throw InputError(from, where, "an include needs file=\"...\"");
    const std::string path = (folder_ / file->value).lexically_normal().string();
    const std::string vfs_name = std::filesystem::path(file->value).filename().string();
    if (!path_exists(path))
      throw InputError(from, where, "includes " + quoted_value(path) + ", which does not exist");
    const auto [at, fresh] = included_.emplace(vfs_name, path);
    if (!fresh)
      throw InputError(from, where,
                       at->second == path
                           ? "includes " + quoted_value(path) + " a second time"
                           : "includes " + quoted_value(path) + " after " +
                                 quoted_value(at->second) +
                                 ", a file of the same name, which MuJoCo cannot tell apart");
    if (included_.size() > kMaxMjcfIncludes)
      throw InputError(from, where,
                       "more than " + std::to_string(kMaxMjcfIncludes) + " included files");
    read(path, vfs_name, read_input_file(path, "XML"));
  }

  std::filesystem::path folder_;
  std::map<std::string, std::string> included_;  // file name -> path
  std::size_t elements_ = 0;
  MjcfSources out_;
};

}  // namespace

bool has_mujoco_root(const std::string& text) {
  const std::vector<StartTag> root = start_tags(text, 1);
  return !root.empty() && root.front().name == "mujoco";
}

MjcfSources mjcf_sources(const std::string& path, const std::string& text) {
  SourceReader reader(path);
  reader.read(path, std::filesystem::path(path).filename().string(), text);
  return reader.take();
}

}  // namespace armcap::detail
