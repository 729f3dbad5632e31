// KeyBindings: what each key does, as a command of CommandInterpreter, so
// that a key press and a script line take the same path.
#ifndef bvviewer_KeyBindings_h
#define bvviewer_KeyBindings_h

#include <string>
#include <vector>

namespace bvviewer
{

struct KeyBinding
{
  std::string Key;     // "Left", "s", "P", "Escape"
  std::string Command; // "window-move -0.02"
  std::string Help;
};

class KeyBindings
{
public:
  static const std::vector<KeyBinding>& Bindings();

  /// The command bound to `key` (a KeyBinding::Key), or "".
  static std::string CommandFor(const std::string& key);

  /// The key list for --help, `h` and the `help` command.
  static std::string Help();
};

} // namespace bvviewer

#endif
