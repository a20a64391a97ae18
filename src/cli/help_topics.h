#pragma once
// The topics of `quatcam help TOPIC`: Markdown files of the repository (or marked parts of
// them, `<!-- help: NAME -->` … `<!-- /help -->`), compiled into the executable at build time
// by cmake/embed_help.cmake from the list in cmake/QuatcamHelpTopics.cmake, so an installed
// quatcam explains itself and its help is the docs, word for word.

#include <span>
#include <string>
#include <string_view>

namespace quatcam::cli {

struct HelpTopic {
  const char* name;      ///< what follows `quatcam help`, e.g. "orientation"
  const char* summary;   ///< one line for the list of topics
  const char* source;    ///< the file it comes from, e.g. "docs/scene-files.md"
  const char* markdown;  ///< the text, as written in the file
};

/// Every topic, in the order of cmake/QuatcamHelpTopics.cmake.
std::span<const HelpTopic> help_topics();

/// Markdown as plain text for a terminal: heading marks become underlines, `**`, `` ` `` and
/// HTML comments go, a link [text](target) becomes "text (target)", code fences become a
/// four-space indent; tables and lists stay as written. Lines are kept otherwise.
std::string plain_text(std::string_view markdown);

}  // namespace quatcam::cli
