// The markdown that mmbench writes (tables.md, paired.md, a sweep's tables, the READMEs of
// results/) as HTML: headings, paragraphs, pipe tables, lists, code blocks, and inline `code`,
// **bold**, links (kept as their text: the page links to nothing) and images (as `image` makes
// them, or their text). Every character of the text is escaped; nothing in it becomes markup but
// these.
#pragma once

#include <functional>
#include <string>

namespace mmbench {

// The HTML of an image ![alt](target), or "" for its alt text alone.
using ImageHtml = std::function<std::string(const std::string& alt, const std::string& target)>;

// `markdown` as HTML; a heading of level n becomes <h(n + heading_shift)>, at most <h6>.
std::string MarkdownToHtml(const std::string& markdown, int heading_shift = 0,
                           const ImageHtml& image = nullptr);

// One line of inline markdown as HTML (escaped, with `code`, **bold**, links and images).
std::string InlineMarkdown(const std::string& text, const ImageHtml& image = nullptr);

}  // namespace mmbench
