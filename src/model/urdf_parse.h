// Parses URDF text with urdfdom, after checks that keep a stranger's file from crashing it.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace mmbench {

// The model of the URDF text `urdf_xml`; throws InputError naming `source` (and the line) when
// the text is not XML, holds a '%' outside a comment, or is not a URDF urdfdom can read.
// urdfdom hands parts of a file (names, values, XML errors) to printf as the format, so a '%'
// there could make it write through a null pointer: such text never reaches it.
urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& urdf_xml, const std::string& source);

}  // namespace mmbench
