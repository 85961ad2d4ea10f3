#include "apps/help.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>

namespace cog::apps {
namespace {

bool is_sub(const std::string& child, const std::string& parent) {
  return child.size() > parent.size() + 1 && child.compare(0, parent.size() + 1, parent + " ") == 0 &&
         child.find(' ', parent.size() + 1) == std::string::npos;
}

std::vector<const CommandDoc*> subcommands(const std::string& path) {
  std::vector<const CommandDoc*> out;
  for (const auto& c : command_docs())
    if (path.empty() ? c.path.find(' ') == std::string::npos : is_sub(c.path, path)) out.push_back(&c);
  return out;
}

std::string option_label(const OptionDoc& o) { return "--" + o.name + (o.value.empty() ? "" : " " + o.value); }

void table(std::ostringstream& s, const std::vector<std::pair<std::string, std::string>>& rows) {
  std::size_t w = 0;
  for (const auto& r : rows) w = std::max(w, r.first.size());
  for (const auto& [l, r] : rows) s << "  " << l << std::string(w + 2 - l.size(), ' ') << r << "\n";
}

}  // namespace

const CommandDoc* find_command(const std::string& path) {
  for (const auto& c : command_docs())
    if (c.path == path) return &c;
  return nullptr;
}

std::vector<OptionDoc> parsed_options(const std::string& path) {
  std::vector<OptionDoc> out;
  std::set<std::string> seen;
  for (const auto& c : command_docs())
    if (c.path == path || is_sub(c.path, path))
      for (const auto& o : c.options)
        if (seen.insert(o.name).second) out.push_back(o);
  return out;
}

std::string command_path(int argc, char** argv) {
  std::string path;
  for (int i = 1; i < argc && argv[i][0] != '-'; ++i) {
    const std::string next = path.empty() ? argv[i] : path + " " + argv[i];
    if (!find_command(next)) break;
    path = next;
  }
  return path;
}

bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return argc >= 2 && !std::strcmp(argv[1], "help");
}

std::string help_text(const std::string& path) {
  std::ostringstream s;
  const auto subs = subcommands(path);
  if (path.empty()) {
    s << "usage: cog COMMAND [options]   (cog COMMAND --help for a command's options)\n\ncommands:\n";
  } else {
    const CommandDoc* c = find_command(path);
    if (!c) return help_text("");
    s << "usage: cog " << c->path << (c->operands.empty() ? "" : " " + c->operands) << " [options]\n  " << c->summary << "\n";
    if (!subs.empty()) s << "\nsubcommands (cog " << path << " SUBCOMMAND --help):\n";
  }
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto* sc : subs) rows.push_back({sc->path.substr(path.empty() ? 0 : path.size() + 1), sc->summary});
  table(s, rows);
  if (path.empty()) return s.str();
  const CommandDoc* c = find_command(path);
  rows.clear();
  for (const auto& o : c->options) rows.push_back({option_label(o), o.help});
  rows.push_back({"-h, --help", "this help"});
  s << "\noptions:\n";
  table(s, rows);
  if (!c->examples.empty()) {
    s << "\nexample" << (c->examples.size() > 1 ? "s" : "") << ":\n";
    for (const auto& e : c->examples) s << "  " << e << "\n";
  }
  return s.str();
}

std::string bash_completion() {
  // Completes the command words, then the options of the deepest command named so far.
  std::ostringstream s;
  s << "# bash completion for cog: source <(cog completion bash)\n_cog() {\n"
       "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" path=\"\" w\n"
       "  for ((i = 1; i < COMP_CWORD; ++i)); do\n"
       "    w=\"${COMP_WORDS[i]}\"; [[ $w == -* ]] && break\n"
       "    case \"${path:+$path }$w\" in\n";
  for (const auto& c : command_docs()) s << "      \"" << c.path << "\") path=\"" << c.path << "\" ;;\n";
  s << "      *) break ;;\n    esac\n  done\n  local words=\"\"\n  case \"$path\" in\n";
  auto emit = [&](const std::string& path) {
    std::string words;
    for (const auto* sc : subcommands(path)) words += sc->path.substr(path.empty() ? 0 : path.size() + 1) + " ";
    if (!path.empty())
      for (const auto& o : find_command(path)->options) words += "--" + o.name + " ";
    words += "--help";
    s << "    \"" << path << "\") words=\"" << words << "\" ;;\n";
  };
  emit("");
  for (const auto& c : command_docs()) emit(c.path);
  s << "  esac\n  COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))\n  [[ $cur != -* && -z $words ]] && compopt -o default\n}\n"
       "complete -o default -F _cog cog\n";
  return s.str();
}

}  // namespace cog::apps
