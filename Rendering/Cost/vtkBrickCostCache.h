/**
 * @class   vtkBrickCostCache
 * @brief   Remembers a device's fitted cost constants between processes: a
 *          small JSON file in the user's cache folder, one entry per GL
 *          vendor/renderer/version.
 *
 * The file is, by default, $XDG_CACHE_HOME/brickvertex/cost-model.json
 * (~/.cache/brickvertex/cost-model.json without XDG_CACHE_HOME);
 * BRICKVERTEX_COST_CACHE names another file, and BRICKVERTEX_COST_CACHE=off
 * (or 0, none, an empty value) turns remembering off (GetDefaultFileName()
 * is then empty).
 *
 * Safe against a corrupt or concurrent file:
 * - Load() validates everything it reads (the format tag and version, every
 *   number finite and in range, names and sizes bounded) and ignores a file
 *   or an entry that does not validate (GetLastProblem() says why);
 * - Store() takes an advisory lock beside the file (waiting at most a short
 *   while, else it does not store this time), reads the file again, replaces
 *   only its own device's entry (a corrupt file is rewritten from scratch),
 *   keeps at most MaximumDevices entries (the most recently updated) and
 *   writes a temporary file that is renamed over the old one, so a reader
 *   sees the old file or the new one, never half of one.
 *
 * @sa vtkBrickCostModel vtkBrickVertexVolumeMapper
 */
#ifndef vtkBrickCostCache_h
#define vtkBrickCostCache_h

#include "vtkObject.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

#include <map>    // For the state
#include <string> // For the names
#include <vector> // For the state

class VTKRENDERINGBRICKVERTEX_EXPORT vtkBrickCostCache : public vtkObject
{
public:
  static vtkBrickCostCache* New();
  vtkTypeMacro(vtkBrickCostCache, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  static constexpr int MaximumDevices = 32;

  /**
   * The file the environment asks for (see the class description); empty
   * when remembering is turned off.
   */
  static std::string GetDefaultFileName();

  ///@{
  /**
   * The file (default: GetDefaultFileName() at construction). Empty: nothing
   * is read or written.
   */
  void SetFileName(const std::string& name) { this->FileName = name; }
  const std::string& GetFileName() const { return this->FileName; }
  ///@}

  /**
   * Read the entry of `device`. False if there is none or the file or the
   * entry is invalid (then `state` is empty).
   */
  bool Load(const std::string& device, std::map<std::string, std::vector<double>>& state);

  /**
   * Write the entry of `device`, keeping the other devices' entries. False
   * (nothing written) if the lock could not be had or writing failed.
   */
  bool Store(const std::string& device, const std::map<std::string, std::vector<double>>& state);

  /**
   * Why the last Load() or Store() returned false (empty if it did not).
   */
  const std::string& GetLastProblem() const { return this->LastProblem; }

protected:
  vtkBrickCostCache();
  ~vtkBrickCostCache() override;

  std::string FileName;
  std::string LastProblem;

private:
  vtkBrickCostCache(const vtkBrickCostCache&) = delete;
  void operator=(const vtkBrickCostCache&) = delete;
};

#endif
