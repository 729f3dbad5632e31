// CommandInterpreter: the viewer's command language, shared by scripts
// (--script FILE, --commands "..."), key bindings and the help text.
//
// One command per line or per ';'. Words are separated by blanks; "double
// quotes" keep blanks in a word; '#' starts a comment. Parsing checks names
// and argument counts, so a bad script fails before any window opens;
// argument values are checked when the command runs.
#ifndef bvviewer_CommandInterpreter_h
#define bvviewer_CommandInterpreter_h

#include <string>
#include <vector>

namespace bvviewer
{

struct Command
{
  std::string Name;
  std::vector<std::string> Arguments;
  std::string Where; // "script.txt:3", "--commands #2", "key s"

  /// "name arg1 arg2".
  std::string Text() const;
};

struct CommandSpec
{
  const char* Name;
  int MinArguments;
  int MaxArguments;
  const char* Usage; // arguments, e.g. "DEGREES"
  const char* Help;
};

class CommandInterpreter
{
public:
  /// Every command, in help order.
  static const std::vector<CommandSpec>& Specs();
  static const CommandSpec* Find(const std::string& name);

  /// Parse `text`; `source` names it in messages ("script.txt", "--commands").
  /// Appends to `commands`; false with a message naming the line on error.
  static bool Parse(const std::string& text, const std::string& source,
    std::vector<Command>& commands, std::string& error);

  /// Parse a script file.
  static bool ParseFile(
    const std::string& path, std::vector<Command>& commands, std::string& error);

  /// The command list for --help and the `help` command.
  static std::string Help();

  ///@{
  /// Argument conversions; false with a message naming the command on error.
  static bool ToDouble(const Command& c, size_t i, double& value, std::string& error);
  static bool ToInt(const Command& c, size_t i, int& value, std::string& error);
  /// on/off/toggle against the current value.
  static bool ToSwitch(const Command& c, size_t i, bool current, bool& value, std::string& error);
  ///@}
};

} // namespace bvviewer

#endif
