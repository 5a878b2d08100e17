// URDF files: checked, stripped of what armcap never reads, parsed by urdfdom, and handed to
// the tree's chain builder (tree_chain.hpp).

#include "armcap/io/urdf_file.hpp"

#include <tinyxml.h>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <filesystem>
#include <map>
#include <set>
#include <vector>

#include "armcap/core/error.hpp"
#include "io/input_file.hpp"
#include "io/tree_chain.hpp"
#include "io/urdf_numbers.hpp"
#include "io/xml_checks.hpp"

namespace armcap {

namespace {

// urdfdom reports what it refuses through console_bridge; the handler keeps the messages for
// the error instead of printing them. (console_bridge's handler is process-wide: URDF files
// are loaded from one thread at a time.)
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

// Well-formed XML first, by a linear pass of our own (what TinyXML lets through: nesting that
// would overflow its recursion, undefined entities, a second root) and by TinyXML (the parser
// urdfdom itself uses), for the line of a syntax error, which urdfdom does not report; then
// every number urdfdom will read. Returns the document without what armcap never
// reads (visuals, collisions, materials, simulator extensions): a broken mesh scale or color
// then does not refuse an arm whose kinematics and inertias are sound.
std::string checked_xml(const std::string& path, const std::string& text) {
  TiXmlDocument doc;
  detail::parse_xml_document(path, text, "a URDF file", "robot", doc);
  const TiXmlElement* root = doc.RootElement();
  if (root->Attribute("xmlns:xacro") || text.find("<xacro:") != std::string::npos)
    throw InputError(path, "",
                     "is a xacro file; expand it first: xacro FILE.urdf.xacro > FILE.urdf");
  detail::check_urdf_numbers(path, *root);
  // urdfdom keeps the last of two parent joints silently, and loops a joint chain back on
  // itself without a word (dropping the loop's links, and leaking them): a tree has neither.
  struct Parent {
    std::string joint, link;
  };
  std::map<std::string, Parent> parent_of;
  for (const TiXmlElement* j = root->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* child = j->FirstChildElement("child");
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const char* link = child ? child->Attribute("link") : nullptr;
    const char* up = parent ? parent->Attribute("link") : nullptr;
    const char* name = j->Attribute("name");
    if (!link || !up || !name) continue;  // urdfdom names what is missing
    const auto [at, fresh] = parent_of.emplace(link, Parent{name, up});
    if (!fresh)
      throw InputError(
          path, "link " + std::string(link),
          "has two parents, joints " + at->second.joint + " and " + name + "; a URDF is a tree");
  }
  for (const auto& [link, parent] : parent_of) {
    std::set<std::string> seen{link};
    for (auto up = parent_of.find(parent.link); up != parent_of.end();
         up = parent_of.find(up->second.link))
      if (!seen.insert(up->first).second)
        throw InputError(
            path, "joint " + up->second.joint,
            "closes a loop: link " + up->first + " is its own ancestor; a URDF is a tree");
  }
  TiXmlElement* robot = doc.RootElement();
  for (const char* unused : {"material", "gazebo", "transmission"})
    while (TiXmlElement* e = robot->FirstChildElement(unused)) robot->RemoveChild(e);
  for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    for (const char* unused : {"visual", "collision"})
      while (TiXmlElement* e = l->FirstChildElement(unused)) l->RemoveChild(e);
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

}  // namespace

std::optional<std::string> urdf_armcap_element(const std::string& path, const std::string& text) {
  detail::check_xml_structure(path, text);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  const TiXmlElement* root = doc.Error() ? nullptr : doc.RootElement();
  if (!root) return std::nullopt;  // urdf_description names what is wrong
  const TiXmlElement* own = root->FirstChildElement("armcap");
  if (!own) return std::nullopt;
  if (own->NextSiblingElement("armcap"))
    throw InputError(path, "<armcap>", "appears twice; a URDF carries one");
  const char* json = own->GetText();
  return std::string(json ? json : "");
}

bool is_urdf_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".urdf" || ext == ".xacro";
}

RobotDescription urdf_description(const std::string& path, const UrdfChain& chain,
                                  std::vector<std::string>* warnings) {
  return urdf_description(path, detail::read_input_file(path, "XML"), chain, warnings);
}

RobotDescription urdf_description(const std::string& path, const std::string& text,
                                  const UrdfChain& chain, std::vector<std::string>* warnings) {
  const std::string kinematics = checked_xml(path, text);
  urdf::ModelInterfaceSharedPtr model;
  {
    CapturedLog log;
    model = urdf::parseURDF(kinematics);
    if (!model) {
      std::string why = log.errors.empty() ? "urdfdom refused the file" : log.errors.back();
      for (std::size_t i = 0; i + 1 < log.errors.size(); ++i) why += "; " + log.errors[i];
      throw InputError(path, "", "not a valid URDF: " + why);
    }
  }
  return detail::tree_chain(path, *model, chain, detail::TreeFormat{}, warnings);
}

}  // namespace armcap
