// Pieces of a self-contained HTML page: escaped text and files embedded as data: URIs.
#pragma once

#include <string>

namespace mmbench {

// `text` with & < > " ' replaced by their entities, safe in element content and quoted attributes.
std::string EscapeHtml(const std::string& text);

// Standard base64 (RFC 4648) of `bytes`, padded.
std::string Base64(const std::string& bytes);

// "data:MIME;base64,..." of `bytes`.
std::string DataUri(const std::string& mime, const std::string& bytes);

}  // namespace mmbench
