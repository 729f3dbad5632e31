#include "KeyBindings.h"

#include <sstream>

namespace bvviewer
{

//------------------------------------------------------------------------------
const std::vector<KeyBinding>& KeyBindings::Bindings()
{
  static const std::vector<KeyBinding> bindings = {
    { "Left", "window-move -0.02", "move the opacity window down (2 % of the range)" },
    { "Right", "window-move 0.02", "move the opacity window up" },
    { "Up", "window-widen 0.25", "widen the opacity window (x 1.25)" },
    { "Down", "window-narrow 0.25", "narrow the opacity window (/ 1.25)" },
    { "p", "preset next", "next transfer-function preset" },
    { "P", "preset previous", "previous preset" },
    { "k", "skipping toggle", "empty-space skipping on/off (off: the baseline)" },
    { "b", "brick-size next", "cycle the brick size (auto 4 8 16 32)" },
    { "e", "entry-exit next", "show entry positions, exit positions, the volume" },
    { "w", "bricks toggle", "surviving bricks as wireframe" },
    { "s", "screenshot", "screenshot (brickvertex-NNN.png)" },
    { "r", "reset-camera", "reset the camera" },
    { "c", "continuous toggle", "render continuously (live frames/s)" },
    { "i", "hud toggle", "on-screen figures" },
    { "h", "help", "this list" },
    { "q", "quit", "quit" },
    { "Escape", "quit", "quit" },
  };
  return bindings;
}

//------------------------------------------------------------------------------
std::string KeyBindings::CommandFor(const std::string& key)
{
  for (const KeyBinding& b : Bindings())
  {
    if (b.Key == key)
    {
      return b.Command;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string KeyBindings::Help()
{
  std::ostringstream o;
  o << "  mouse: left drag rotate, middle drag (or shift+left) pan,\n"
       "         right drag (or wheel) zoom, ctrl+left spin\n";
  for (const KeyBinding& b : Bindings())
  {
    o << "  " << b.Key << std::string(b.Key.size() < 8 ? 8 - b.Key.size() : 1, ' ') << b.Help
      << "\n";
  }
  return o.str();
}

} // namespace bvviewer
