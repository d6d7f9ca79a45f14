// Small helpers over tinyxml2 shared by the MJCF and URDF writers.
#pragma once

#include <tinyxml2.h>

#include <array>
#include <string>
#include <vector>

namespace mmbench {

// Loads `path` into `doc`; throws InputError naming the file and tinyxml2's message.
void LoadXml(tinyxml2::XMLDocument& doc, const std::string& path);
// Saves `doc` to `path`; throws std::runtime_error when it cannot.
void SaveXml(tinyxml2::XMLDocument& doc, const std::string& path);
// Replaces the comments before the root element with `comment`.
void SetHeaderComment(tinyxml2::XMLDocument& doc, const std::string& comment);
// Inserts `comment` before the comments that precede the root element.
void AddHeaderComment(tinyxml2::XMLDocument& doc, const std::string& comment);

// A new element `tag`, appended to `parent`'s children.
tinyxml2::XMLElement* Child(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent,
                            const char* tag);

// "a b c": the shortest text of each number that reads back exactly
std::string Numbers(const std::vector<double>& values);
// The three numbers of attribute `name` of `e` (`fallback` when it is absent).
std::array<double, 3> Vec3Attribute(const tinyxml2::XMLElement* e, const char* name,
                                    const std::array<double, 3>& fallback = {0.0, 0.0, 0.0});

// The first element named `tag` with attribute name="`name`" at or below `e`; nullptr if none.
tinyxml2::XMLElement* FindNamed(tinyxml2::XMLElement* e, const char* tag, const std::string& name);

}  // namespace mmbench
