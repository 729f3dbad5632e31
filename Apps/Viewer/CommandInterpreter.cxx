#include "CommandInterpreter.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bvviewer
{

//------------------------------------------------------------------------------
std::string Command::Text() const
{
  std::string text = this->Name;
  for (const std::string& a : this->Arguments)
  {
    text += " " + (a.find_first_of(" \t") == std::string::npos ? a : "\"" + a + "\"");
  }
  return text;
}

//------------------------------------------------------------------------------
const std::vector<CommandSpec>& CommandInterpreter::Specs()
{
  static const std::vector<CommandSpec> specs = {
    { "render", 0, 1, "[N]", "render N frames (default 1)" },
    { "azimuth", 1, 1, "DEGREES", "rotate the camera about the view up vector" },
    { "elevation", 1, 1, "DEGREES", "rotate the camera about the right vector" },
    { "roll", 1, 1, "DEGREES", "rotate the camera about the view direction" },
    { "dolly", 1, 1, "FACTOR", "move the camera towards the focal point (> 1: closer)" },
    { "zoom", 1, 1, "FACTOR", "narrow the view angle (> 1: larger)" },
    { "pan", 2, 2, "DX DY", "move the view by fractions of its height" },
    { "view", 1, 1, "NAME", "look from iso, front, back, left, right, top or bottom" },
    { "reset-camera", 0, 0, "", "the initial (iso) view of the whole volume" },
    { "window-move", 1, 1, "FRACTION", "move the opacity window by a fraction of the data range" },
    { "window-widen", 1, 1, "FRACTION", "widen the opacity window by (1 + FRACTION)" },
    { "window-narrow", 1, 1, "FRACTION", "narrow the opacity window by (1 + FRACTION)" },
    { "window", 2, 2, "CENTRE WIDTH", "set the opacity window (data values)" },
    { "preset", 1, 1, "NAME|next|previous", "select a transfer-function preset" },
    { "skipping", 1, 1, "on|off|toggle", "empty-space skipping (off: the baseline ray caster)" },
    { "brick-size", 1, 1, "N|auto|next", "brick edge in cells (next: auto 4 8 16 32)" },
    { "entry-exit", 1, 1, "off|entry|exit|next", "show the entry or exit positions as colours" },
    { "bricks", 1, 1, "on|off|toggle", "show the surviving bricks as wireframe" },
    { "hud", 1, 1, "on|off|toggle", "the on-screen figures" },
    { "continuous", 1, 1, "on|off|toggle", "render continuously (interactive mode)" },
    { "size", 2, 2, "WIDTH HEIGHT", "resize the window" },
    { "screenshot", 0, 1, "[FILE]", "write the view (.png .tif .tiff; .exr: entry/exit floats)" },
    { "benchmark", 0, 1, "[N]", "render N frames (default 10) with and without skipping" },
    { "stats", 0, 0, "", "print the current figures" },
    { "key", 1, 1, "KEY", "press a key, as in the window (Left, Escape, s, P, ...)" },
    { "help", 0, 0, "", "list the keys and commands" },
    { "quit", 0, 0, "", "leave the viewer" },
  };
  return specs;
}

//------------------------------------------------------------------------------
const CommandSpec* CommandInterpreter::Find(const std::string& name)
{
  for (const CommandSpec& spec : Specs())
  {
    if (name == spec.Name)
    {
      return &spec;
    }
  }
  return nullptr;
}

namespace
{
/// One statement's words, and where it started.
struct Statement
{
  std::vector<std::string> Words;
  int Line = 1;
  bool Unterminated = false;
};

/// Splits text into statements: a statement ends at a newline or at ';'
/// outside quotes; '#' comments out the rest of the line.
std::vector<Statement> Split(const std::string& text)
{
  std::vector<Statement> statements(1);
  std::string word;
  bool inWord = false, quoted = false, comment = false;
  int line = 1;
  auto endWord = [&]() {
    if (inWord)
    {
      statements.back().Words.push_back(word);
    }
    word.clear();
    inWord = false;
  };
  auto endStatement = [&]() {
    endWord();
    statements.back().Unterminated = quoted;
    quoted = false;
    statements.emplace_back();
    statements.back().Line = line;
  };
  for (const char c : text)
  {
    if (c == '\n')
    {
      comment = false;
      ++line;
      endStatement();
    }
    else if (comment)
    {
    }
    else if (quoted)
    {
      if (c == '"')
      {
        quoted = false;
      }
      else
      {
        word += c;
      }
    }
    else if (c == ';')
    {
      endStatement();
    }
    else if (c == '#')
    {
      comment = true;
    }
    else if (c == '"')
    {
      quoted = inWord = true;
    }
    else if (c == ' ' || c == '\t' || c == '\r')
    {
      endWord();
    }
    else
    {
      word += c;
      inWord = true;
    }
  }
  endStatement();
  return statements;
}
} // namespace

//------------------------------------------------------------------------------
bool CommandInterpreter::Parse(const std::string& text, const std::string& source,
  std::vector<Command>& commands, std::string& error)
{
  int count = 0;
  for (const Statement& statement : Split(text))
  {
    if (statement.Words.empty() && !statement.Unterminated)
    {
      continue;
    }
    ++count;
    Command command;
    command.Where = source == "--commands" ? source + " #" + std::to_string(count)
                                           : source + ":" + std::to_string(statement.Line);
    if (statement.Unterminated)
    {
      error = command.Where + ": unterminated quote";
      return false;
    }
    command.Name = statement.Words.front();
    command.Arguments.assign(statement.Words.begin() + 1, statement.Words.end());
    const CommandSpec* spec = Find(command.Name);
    if (!spec)
    {
      error = command.Where + ": unknown command '" + command.Name + "' (try: help)";
      return false;
    }
    const int n = static_cast<int>(command.Arguments.size());
    if (n < spec->MinArguments || n > spec->MaxArguments)
    {
      error = command.Where + ": usage: " + spec->Name + (*spec->Usage ? " " : "") + spec->Usage;
      return false;
    }
    commands.push_back(command);
  }
  return true;
}

//------------------------------------------------------------------------------
bool CommandInterpreter::ParseFile(
  const std::string& path, std::vector<Command>& commands, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot read the script '" + path + "'";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path, commands, error);
}

//------------------------------------------------------------------------------
std::string CommandInterpreter::Help()
{
  std::ostringstream o;
  for (const CommandSpec& spec : Specs())
  {
    std::string head = std::string(spec.Name) + (*spec.Usage ? " " : "") + spec.Usage;
    o << "  " << head << std::string(head.size() < 32 ? 32 - head.size() : 1, ' ') << spec.Help
      << "\n";
  }
  return o.str();
}

//------------------------------------------------------------------------------
bool CommandInterpreter::ToDouble(const Command& c, size_t i, double& value, std::string& error)
{
  const std::string& text = c.Arguments.at(i);
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end)
  {
    error = c.Where + ": " + c.Name + ": '" + text + "' is not a number";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool CommandInterpreter::ToInt(const Command& c, size_t i, int& value, std::string& error)
{
  const std::string& text = c.Arguments.at(i);
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end || v < -1000000000L || v > 1000000000L)
  {
    error = c.Where + ": " + c.Name + ": '" + text + "' is not an integer";
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

//------------------------------------------------------------------------------
bool CommandInterpreter::ToSwitch(
  const Command& c, size_t i, bool current, bool& value, std::string& error)
{
  const std::string& text = c.Arguments.at(i);
  if (text == "on" || text == "1")
  {
    value = true;
  }
  else if (text == "off" || text == "0")
  {
    value = false;
  }
  else if (text == "toggle")
  {
    value = !current;
  }
  else
  {
    error = c.Where + ": " + c.Name + ": expected on, off or toggle, not '" + text + "'";
    return false;
  }
  return true;
}

} // namespace bvviewer
