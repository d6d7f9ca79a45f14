// The markdown that mmbench writes (tables.md, paired.md, a sweep's tables, the READMEs of
// results/) as HTML: headings, paragraphs, pipe tables, lists, code blocks, and inline `code`,
// **bold** and links (kept as their text: the page links to nothing). Every character of the
// text is escaped; nothing in it becomes markup but these.
#pragma once

#include <string>

namespace mmbench {

// `markdown` as HTML; a heading of level n becomes <h(n + heading_shift)>, at most <h6>.
std::string MarkdownToHtml(const std::string& markdown, int heading_shift = 0);

// One line of inline markdown as HTML (escaped, with `code`, **bold** and links as text).
std::string InlineMarkdown(const std::string& text);

}  // namespace mmbench
