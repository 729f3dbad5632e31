/**
 * @class   vtkSparseVolumeSource
 * @brief   Generated volumes that look like sparse real scans, for the demo,
 *          the tests and the benchmarks (no downloads).
 *
 * Two phantoms, on point dimensions of your choice (default 128 x 128 x 96):
 * - Engine (default): a cast aluminium block (values about 90-110) with two
 *   cylinder bores lined with steel (about 215), four steel head bolts and a
 *   steel crankshaft (about 240), in air with faint sensor noise (0-12). Edges
 *   are smooth over about one voxel, as in a CT reconstruction. The metal
 *   alone (opacity from about 180 up) is the sparse "engine interior".
 * - Blobs: scattered soft spheres of different densities in noisy air: many
 *   empty gaps between visible regions along a ray.
 *
 * Values are produced in [0, 255] and stored in the chosen scalar type
 * (default unsigned char), scaled by ValueScale and shifted by ValueShift
 * (e.g. 256 and -32768 to fill a short range). Deterministic: the same
 * parameters give the same volume.
 */
#ifndef vtkSparseVolumeSource_h
#define vtkSparseVolumeSource_h

#include "vtkImageAlgorithm.h"
#include "vtkRenderingBrickVertexModule.h" // For export macro

class VTKRENDERINGBRICKVERTEX_EXPORT vtkSparseVolumeSource : public vtkImageAlgorithm
{
public:
  static vtkSparseVolumeSource* New();
  vtkTypeMacro(vtkSparseVolumeSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Phantoms
  {
    ENGINE = 0,
    BLOBS = 1
  };

  ///@{
  /**
   * The phantom (default ENGINE).
   */
  vtkSetClampMacro(Phantom, int, ENGINE, BLOBS);
  vtkGetMacro(Phantom, int);
  void SetPhantomToEngine() { this->SetPhantom(ENGINE); }
  void SetPhantomToBlobs() { this->SetPhantom(BLOBS); }
  ///@}

  ///@{
  /**
   * Point dimensions (default 128 x 128 x 96) and spacing (default 1).
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Output scalar type (default VTK_UNSIGNED_CHAR) and the affine map applied
   * to the [0, 255] values before storing them (default 1 and 0).
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  vtkSetMacro(ValueScale, double);
  vtkGetMacro(ValueScale, double);
  vtkSetMacro(ValueShift, double);
  vtkGetMacro(ValueShift, double);
  ///@}

  ///@{
  /**
   * Number of blobs of the Blobs phantom (default 40) and the seed of their
   * placement (default 1).
   */
  vtkSetClampMacro(NumberOfBlobs, int, 0, 100000);
  vtkGetMacro(NumberOfBlobs, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

protected:
  vtkSparseVolumeSource();
  ~vtkSparseVolumeSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int Phantom = ENGINE;
  int Dimensions[3] = { 128, 128, 96 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  int OutputScalarType = VTK_UNSIGNED_CHAR;
  double ValueScale = 1.0;
  double ValueShift = 0.0;
  int NumberOfBlobs = 40;
  int Seed = 1;

private:
  vtkSparseVolumeSource(const vtkSparseVolumeSource&) = delete;
  void operator=(const vtkSparseVolumeSource&) = delete;
};

#endif
