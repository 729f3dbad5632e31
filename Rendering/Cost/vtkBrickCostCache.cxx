#include "vtkBrickCostCache.h"

#include "vtkObjectFactory.h"
#include "vtk_jsoncpp.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#ifndef _WIN32
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#else
#include <process.h>
#endif

vtkStandardNewMacro(vtkBrickCostCache);

namespace
{
const char* const FormatTag = "brickvertex-cost-model";
// 2: the census's ray features (entry-exit lengths, cavities) as traced
// from each ray's first visible brick; version 1 measured them from the
// volume's centre on, so constants fitted to them do not carry over.
// 3: the census grows visible bricks by the entry/exit pass's margin and ends
// rays where VTK's early termination does, and a leap's skipped bricks are a
// term of their own (hops), no longer samples.
// 4: the census ends rays through the voxels of the bricks that span
// transparent and opaque values (an estimate), no longer at the bricks'
// lower bound: the samples it predicts behind opaque surfaces shrank, by
// 1.3-1.6x on the tooth and the engine's interior.
constexpr int FormatVersion = 4;
// Bounds of what a valid file holds.
constexpr size_t MaximumFileBytes = 1 << 20;
constexpr size_t MaximumNameLength = 256;
constexpr unsigned MaximumValues = 8;
constexpr unsigned MaximumEntries = 256;
constexpr double MaximumValue = 1e12;

// An advisory lock on `path` + ".lock", released when it goes out of scope.
class FileLock
{
public:
  explicit FileLock(const std::string& path)
  {
#ifndef _WIN32
    this->Descriptor = open((path + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
    if (this->Descriptor < 0)
    {
      return;
    }
    // Never keep a render waiting long: about 0.25 s at most.
    for (int attempt = 0; attempt < 50; ++attempt)
    {
      if (flock(this->Descriptor, LOCK_EX | LOCK_NB) == 0)
      {
        this->Locked = true;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
#else
    (void)path;
    this->Locked = true; // the rename below is still atomic
#endif
  }
  ~FileLock()
  {
#ifndef _WIN32
    if (this->Descriptor >= 0)
    {
      if (this->Locked)
      {
        flock(this->Descriptor, LOCK_UN);
      }
      close(this->Descriptor);
    }
#endif
  }
  bool Locked = false;

private:
  int Descriptor = -1;
};

bool ReadFile(const std::string& path, std::string& text, std::string& problem)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    problem = "no file " + path;
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  if (text.size() > MaximumFileBytes)
  {
    problem = "file too large";
    return false;
  }
  return true;
}

bool Parse(const std::string& text, Json::Value& root, std::string& problem)
{
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  builder["rejectDupKeys"] = true;
  std::string errors;
  std::istringstream in(text);
  if (!Json::parseFromStream(builder, in, &root, &errors))
  {
    problem = "corrupt file (not JSON)";
    return false;
  }
  if (!root.isObject() || !root["format"].isString() || root["format"].asString() != FormatTag ||
    !root["version"].isInt() || root["version"].asInt() != FormatVersion ||
    !root["devices"].isObject())
  {
    problem = "corrupt file (not a cost model of this version)";
    return false;
  }
  return true;
}

// One device's entry as a state; false if anything in it is out of bounds.
bool Validate(const Json::Value& entry, std::map<std::string, std::vector<double>>* state)
{
  if (!entry.isObject() || !entry["updated"].isNumeric() || !entry["state"].isObject() ||
    entry["state"].size() > MaximumEntries)
  {
    return false;
  }
  const Json::Value& values = entry["state"];
  for (const std::string& name : values.getMemberNames())
  {
    const Json::Value& list = values[name];
    if (name.empty() || name.size() > MaximumNameLength || !list.isArray() || list.empty() ||
      list.size() > MaximumValues)
    {
      return false;
    }
    std::vector<double> numbers;
    for (const Json::Value& v : list)
    {
      if (!v.isNumeric())
      {
        return false;
      }
      const double x = v.asDouble();
      if (!std::isfinite(x) || x < 0.0 || x > MaximumValue)
      {
        return false;
      }
      numbers.push_back(x);
    }
    if (state)
    {
      (*state)[name] = numbers;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkBrickCostCache::vtkBrickCostCache()
  : FileName(GetDefaultFileName())
{
}

//------------------------------------------------------------------------------
vtkBrickCostCache::~vtkBrickCostCache() = default;

//------------------------------------------------------------------------------
std::string vtkBrickCostCache::GetDefaultFileName()
{
  if (const char* asked = std::getenv("BRICKVERTEX_COST_CACHE"))
  {
    const std::string value = asked;
    if (value.empty() || value == "off" || value == "0" || value == "none" || value == "OFF")
    {
      return std::string();
    }
    return value;
  }
  std::string folder;
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg && vtksys::SystemTools::FileIsFullPath(xdg))
  {
    folder = xdg;
  }
  else if (const char* home = std::getenv("HOME"))
  {
    if (!*home)
    {
      return std::string();
    }
    folder = std::string(home) + "/.cache";
  }
  else
  {
    return std::string();
  }
  return folder + "/brickvertex/cost-model.json";
}

//------------------------------------------------------------------------------
bool vtkBrickCostCache::Load(
  const std::string& device, std::map<std::string, std::vector<double>>& state)
{
  state.clear();
  this->LastProblem.clear();
  if (this->FileName.empty())
  {
    this->LastProblem = "remembering is off";
    return false;
  }
  std::string text;
  Json::Value root;
  if (!ReadFile(this->FileName, text, this->LastProblem) || !Parse(text, root, this->LastProblem))
  {
    return false;
  }
  const Json::Value& devices = root["devices"];
  if (!devices.isMember(device))
  {
    this->LastProblem = "no entry for this device";
    return false;
  }
  std::map<std::string, std::vector<double>> read;
  if (!Validate(devices[device], &read))
  {
    this->LastProblem = "corrupt entry for this device";
    return false;
  }
  state.swap(read);
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrickCostCache::Store(
  const std::string& device, const std::map<std::string, std::vector<double>>& state)
{
  this->LastProblem.clear();
  if (this->FileName.empty())
  {
    this->LastProblem = "remembering is off";
    return false;
  }
  if (device.empty() || device.size() > 4 * MaximumNameLength)
  {
    this->LastProblem = "invalid device name";
    return false;
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(this->FileName);
  if (!folder.empty() && !vtksys::SystemTools::MakeDirectory(folder))
  {
    this->LastProblem = "cannot create " + folder;
    return false;
  }
  FileLock lock(this->FileName);
  if (!lock.Locked)
  {
    this->LastProblem = "the file is locked by another process";
    return false;
  }
  // Read again under the lock: keep the other devices' valid entries.
  Json::Value root(Json::objectValue);
  {
    std::string text, ignored;
    Json::Value old;
    if (ReadFile(this->FileName, text, ignored) && Parse(text, old, ignored))
    {
      for (const std::string& name : old["devices"].getMemberNames())
      {
        if (name != device && name.size() <= 4 * MaximumNameLength &&
          Validate(old["devices"][name], nullptr))
        {
          root["devices"][name] = old["devices"][name];
        }
      }
    }
  }
  root["format"] = FormatTag;
  root["version"] = FormatVersion;
  // When (ms since 1970) and in which order (a sequence number above every
  // other entry's): the oldest entry is dropped first.
  double sequence = 0.0;
  for (const std::string& name : root["devices"].getMemberNames())
  {
    const Json::Value& other = root["devices"][name]["sequence"];
    sequence = std::max(sequence, other.isNumeric() ? other.asDouble() : 0.0);
  }
  Json::Value entry(Json::objectValue);
  entry["updated"] = static_cast<double>(std::chrono::duration_cast<std::chrono::milliseconds>(
    std::chrono::system_clock::now().time_since_epoch())
                                           .count());
  entry["sequence"] = sequence + 1.0;
  Json::Value values(Json::objectValue);
  for (const auto& item : state)
  {
    if (item.first.empty() || item.first.size() > MaximumNameLength || item.second.empty())
    {
      continue;
    }
    Json::Value list(Json::arrayValue);
    bool valid = true;
    for (size_t i = 0; i < item.second.size() && i < MaximumValues; ++i)
    {
      const double x = item.second[i];
      valid = valid && std::isfinite(x) && x >= 0.0 && x <= MaximumValue;
      list.append(x);
    }
    if (valid)
    {
      values[item.first] = list;
    }
  }
  entry["state"] = values;
  root["devices"][device] = entry;
  // At most MaximumDevices entries: drop the least recently updated.
  while (root["devices"].size() > static_cast<unsigned>(MaximumDevices))
  {
    std::string oldest;
    double when = 0.0;
    for (const std::string& name : root["devices"].getMemberNames())
    {
      const Json::Value& order = root["devices"][name]["sequence"];
      const double t = order.isNumeric() ? order.asDouble() : 0.0;
      if (oldest.empty() || t < when)
      {
        oldest = name;
        when = t;
      }
    }
    root["devices"].removeMember(oldest);
  }
  Json::StreamWriterBuilder writer;
  writer["indentation"] = " ";
  const std::string text = Json::writeString(writer, root) + "\n";
#ifndef _WIN32
  const long pid = static_cast<long>(getpid());
#else
  const long pid = static_cast<long>(_getpid());
#endif
  static int counter = 0;
  const std::string temporary =
    this->FileName + "." + std::to_string(pid) + "." + std::to_string(++counter) + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out)
    {
      this->LastProblem = "cannot write " + temporary;
      std::remove(temporary.c_str());
      return false;
    }
  }
  if (std::rename(temporary.c_str(), this->FileName.c_str()) != 0)
  {
    this->LastProblem = "cannot replace " + this->FileName;
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBrickCostCache::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName.empty() ? "(off)" : this->FileName) << "\n";
  os << indent << "LastProblem: " << this->LastProblem << "\n";
}
