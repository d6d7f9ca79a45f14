#include "robot_import/xml_util.h"

#include <sstream>

#include "config/problems.h"
#include "config/yaml_writer.h"
#include "record/write_file.h"

namespace mmbench {

void LoadXml(tinyxml2::XMLDocument& doc, const std::string& path) {
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw InputError({path, doc.ErrorLineNum(), 0}, "",
                     std::string("not valid XML: ") + doc.ErrorStr());
  }
}

void SaveXml(tinyxml2::XMLDocument& doc, const std::string& path) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  WriteFileAtomic(path, std::string(printer.CStr(), printer.CStrSize() - 1));
}

void SetHeaderComment(tinyxml2::XMLDocument& doc, const std::string& comment) {
  for (tinyxml2::XMLNode* n = doc.FirstChild(); n && !n->ToElement();) {
    tinyxml2::XMLNode* next = n->NextSibling();
    if (n->ToComment()) doc.DeleteNode(n);
    n = next;
  }
  AddHeaderComment(doc, comment);
}

void AddHeaderComment(tinyxml2::XMLDocument& doc, const std::string& comment) {
  // XML forbids "--" in a comment (as in an option's name): each such pair split by a space
  std::string text = comment;
  for (size_t i = text.find("--"); i != std::string::npos; i = text.find("--", i)) {
    text.insert(i + 1, " ");
  }
  tinyxml2::XMLNode* first = doc.FirstChild();
  tinyxml2::XMLComment* c = doc.NewComment(text.c_str());
  if (first && first->ToDeclaration()) {
    doc.InsertAfterChild(first, c);
  } else {
    doc.InsertFirstChild(c);
  }
}

tinyxml2::XMLElement* Child(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent,
                            const char* tag) {
  tinyxml2::XMLElement* e = doc.NewElement(tag);
  parent->InsertEndChild(e);
  return e;
}

std::string Numbers(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + FormatDouble(v);
  return text;
}

std::array<double, 3> Vec3Attribute(const tinyxml2::XMLElement* e, const char* name,
                                    const std::array<double, 3>& fallback) {
  const char* text = e->Attribute(name);
  if (!text) return fallback;
  std::array<double, 3> v{};
  std::istringstream in(text);
  in >> v[0] >> v[1] >> v[2];
  return v;
}

tinyxml2::XMLElement* FindNamed(tinyxml2::XMLElement* e, const char* tag, const std::string& name) {
  if (std::string(e->Name()) == tag && e->Attribute("name", name.c_str())) return e;
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (tinyxml2::XMLElement* found = FindNamed(c, tag, name)) return found;
  }
  return nullptr;
}

}  // namespace mmbench
