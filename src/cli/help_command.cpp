// `quatcam help [TOPIC]`, the examples that end each subcommand's --help, and what main says
// when the command line names no subcommand or an unknown one. The topics' text is the docs,
// embedded at build time (cli/help_topics.h); this file only prints it.

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "cli/commands.h"
#include "cli/help_topics.h"
#include "document/yaml_reader.h"

namespace quatcam::cli {
namespace {

// The examples shown at the end of `quatcam SUBCOMMAND --help`. Every line is also a `$ `
// command of a ```console block of the README or docs/, which the doc tests run word for word
// (tests/cli/docs_cli_test.sh, case help_examples_are_doc_tested checks that each one is).
struct Examples {
  const char* subcommand;
  std::vector<const char*> lines;
  const char* more;  // the help topic that says more, or nullptr
};

const std::vector<Examples>& examples() {
  static const std::vector<Examples> kExamples = {
      {"render",
       {"quatcam render assets/demo/demo.yaml -o out/demo --frames 0:2 --width 320 --height 240",
        "quatcam render assets/demo/demo.yaml -o out/chunks --frames 0:5 --width 64 --height 48 --no-overwrite",
        "quatcam render assets/demo/demo.yaml -o out/shots/shot_###.png --start 1 --end 2 --width 64 --height 48",
        "quatcam render /usr/share/glmark2/models/bunny.obj -o out/bunny --resolution 640x360 --camera-position 0,0.2,1.5 --background transparent"},
       "scene"},
      {"poses",
       {"quatcam poses assets/demo/demo.yaml --format tum --frames 0:3",
        "quatcam poses assets/demo/demo.yaml --format colmap -o colmap --frames 0:2"},
       "formats"},
      {"info", {"quatcam info tests/data/gltf/animated_rotations.gltf", "quatcam info --gl --backend egl"}, "cli"},
      {"compare",
       {"quatcam compare golden_images/demo/frame_0.png golden_images/demo/frame_0.png",
        "quatcam compare golden_images/demo/frame_48.png golden_images/demo/frame_0.png "
        "--threshold 8 --diff diff.png"},
       "compare"},
      {"quat",
       {"quatcam quat mul \"{axis: [0,0,1], angle_deg: 90}\" \"{axis: [1,0,0], angle_deg: 90}\"",
        "quatcam quat rotate 0.7071067811865476+0.7071067811865476k 1 0 0"},
       "quat"},
      {"figure",
       {"quatcam figure assets/figures/noncommutativity.figure.yaml -o noncommutativity.png"},
       "figure"},
      {"imu", {"quatcam imu assets/datasets/vio.yaml -o imu.csv"}, nullptr},
      {"help", {"quatcam help", "quatcam help orientation"}, nullptr},
  };
  return kExamples;
}

const HelpTopic* find_topic(std::string_view name) {
  for (const HelpTopic& topic : help_topics())
    if (name == topic.name) return &topic;
  return nullptr;
}

// The subcommands as CLI11 knows them, in the order they were added.
std::vector<CLI::App*> subcommands(CLI::App& app) {
  return app.get_subcommands([](CLI::App*) { return true; });
}

std::string subcommand_names(CLI::App& app) {
  std::string out;
  for (const CLI::App* sub : subcommands(app)) out += (out.empty() ? "" : ", ") + sub->get_name();
  return out;
}

std::string topic_names() {
  std::string out;
  for (const HelpTopic& topic : help_topics()) out += (out.empty() ? "" : ", ") + std::string(topic.name);
  return out;
}

// " (did you mean 'x'?)" when `word` is a typo of one of `known`, else "": the rule of
// document::suggestion (at most a third of the word, at least 2 edits), with a list that is
// only known at run time.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& known) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& candidate : known) {
    const std::size_t d = document::edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, best.size() / 3);
  return !best.empty() && best_distance <= limit ? fmt::format(" (did you mean '{}'?)", best) : "";
}

std::string topics_overview() {
  std::string out = "Help topics (quatcam help TOPIC; each is a page of the docs):\n";
  for (const HelpTopic& topic : help_topics())
    out += fmt::format("  {:<13}{}\n", topic.name, topic.summary);
  return out;
}

}  // namespace

std::string overview(CLI::App& app) {
  // "quatcam quat": the names from the top down, as CLI11 writes them in a subcommand's usage.
  std::string name = app.get_name();
  for (const CLI::App* parent = app.get_parent(); parent != nullptr; parent = parent->get_parent())
    name = parent->get_name() + " " + name;
  // Not app.help(): from inside a subcommand's callback it would describe that subcommand.
  return app.get_formatter()->make_help(&app, name, CLI::AppFormatMode::Normal);
}

CLI::App* unfinished_command(CLI::App& app) {
  CLI::App* leaf = &app;
  while (!leaf->get_subcommands().empty()) leaf = leaf->get_subcommands().front();
  return subcommands(*leaf).empty() ? nullptr : leaf;
}

namespace {

void print_help(CLI::App& app, const std::string& name) {
  if (name.empty()) {
    fmt::print("{}\n{}", overview(app), topics_overview());
    return;
  }
  const HelpTopic* topic = find_topic(name);
  CLI::App* sub = nullptr;
  for (CLI::App* candidate : subcommands(app))
    if (candidate->get_name() == name) sub = candidate;
  if (sub != nullptr) fmt::print("{}", overview(*sub));
  if (topic != nullptr) {
    if (sub != nullptr) fmt::print("\n");
    fmt::print("{}", plain_text(topic->markdown));
  }
  if (sub == nullptr && topic == nullptr) {
    std::vector<std::string> known;
    for (const HelpTopic& t : help_topics()) known.emplace_back(t.name);
    for (const CLI::App* s : subcommands(app)) known.push_back(s->get_name());
    throw InputError(fmt::format("unknown help topic '{}'{}; the topics are {}, and every "
                                 "subcommand: {}",
                                 name, did_you_mean(name, known), topic_names(),
                                 subcommand_names(app)));
  }
}

// ---- Markdown to plain text -------------------------------------------------------------------

std::size_t display_width(std::string_view utf8) {
  // Code points, not bytes: continuation bytes are 10xxxxxx.
  return static_cast<std::size_t>(std::count_if(utf8.begin(), utf8.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string plain_inline(std::string_view line) {
  std::string out;
  for (std::size_t i = 0; i < line.size();) {
    if (line.compare(i, 2, "**") == 0) {
      i += 2;
    } else if (line[i] == '`') {
      ++i;
    } else if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      out += '|';
      i += 2;
    } else if (line[i] == '[' || (line[i] == '!' && line.compare(i, 2, "![") == 0)) {
      // [text](target) -> "text (target)"; an image ![alt](file) -> "alt".
      const bool image = line[i] == '!';
      const std::size_t open = i + (image ? 1 : 0);
      const std::size_t close = line.find("](", open);
      const std::size_t end = close == std::string_view::npos ? close : line.find(')', close);
      if (end == std::string_view::npos) {
        out += line[i++];
        continue;
      }
      out += plain_inline(line.substr(open + 1, close - open - 1));
      if (!image) out += fmt::format(" ({})", line.substr(close + 2, end - close - 2));
      i = end + 1;
    } else {
      out += line[i++];
    }
  }
  return out;
}

}  // namespace

std::string plain_text(std::string_view markdown) {
  std::string out;
  bool in_fence = false;
  while (!markdown.empty()) {
    const std::size_t eol = markdown.find('\n');
    const std::string_view line = markdown.substr(0, eol);
    markdown = eol == std::string_view::npos ? std::string_view() : markdown.substr(eol + 1);
    if (line.starts_with("```")) {
      in_fence = !in_fence;
      continue;
    }
    if (in_fence) {
      out += fmt::format("    {}\n", line);
    } else if (line.starts_with("<!--") && line.ends_with("-->")) {
      continue;
    } else if (line.starts_with("#")) {
      const std::size_t level = line.find_first_not_of('#');
      const std::string title =
          plain_inline(line.substr(std::min(line.size(), line.find_first_not_of("# "))));
      out += fmt::format("{}\n{}\n", title,
                         std::string(display_width(title), level == 1 ? '=' : '-'));
    } else {
      out += plain_inline(line) + "\n";
    }
  }
  return out;
}

void add_help_command(CLI::App& app, int& exit_code) {
  auto topic = std::make_shared<std::string>();
  CLI::App* help = app.add_subcommand(
      "help", "The overview, a subcommand's --help, or a topic of the docs: " + topic_names());
  help->add_option("topic", *topic, "A topic (" + topic_names() + ") or a subcommand");
  help->callback([&app, topic, &exit_code] {
    print_help(app, *topic);
    exit_code = 0;
  });
}

void add_examples(CLI::App& app) {
  for (const Examples& e : examples()) {
    // CLI11 ends the help with a newline after the footer.
    std::string footer = "Examples (from the README and docs/, run by the doc tests):";
    for (const char* line : e.lines) footer += fmt::format("\n  {}", line);
    if (e.more != nullptr) footer += fmt::format("\nMore: quatcam help {}", e.more);
    app.get_subcommand(e.subcommand)->footer(footer);
  }
  app.footer("Run 'quatcam help' for the help topics, 'quatcam help TOPIC' for one of them.");
}

void check_subcommand_name(CLI::App& app, int argc, char** argv) {
  // Down the tree (quatcam quat show): until a subcommand without subcommands of its own, only
  // flags without values may come between the names, so the first word that is not a flag is
  // the next name.
  CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with("-")) continue;
    std::vector<std::string> known;
    CLI::App* found = nullptr;
    for (CLI::App* sub : subcommands(*current)) {
      if (sub->get_name() == arg) found = sub;
      known.push_back(sub->get_name());
    }
    if (found == nullptr) {
      const std::string of = current == &app ? "" : " of " + current->get_name();
      throw InputError(fmt::format("unknown subcommand '{}'{}{}; the subcommands{} are {} (see "
                                   "quatcam {}--help)",
                                   arg, of, did_you_mean(arg, known), of, subcommand_names(*current),
                                   current == &app ? "" : current->get_name() + " "));
    }
    if (subcommands(*found).empty()) return;
    current = found;
  }
}

}  // namespace quatcam::cli
