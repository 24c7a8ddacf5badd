#pragma once
// The ice load resolved on hull panels, for the pressure-area curve: for a panel size A, the
// panels are square windows of side a = sqrt(A) in the hull-frame (x, z) plane, one set per
// side of the centre plane (y >= 0 and y < 0), at offsets of a/2 along x and z, so that every
// window of side a/2 lies inside one of them. A panel's area is the hull surface inside its
// window on its side. Per step, F_max(A) is the largest |sum of the contact forces| over the
// panels of size A; over a run, the peak of F_max and of F / panel area give p(A).
//
// The windows are built from cells of side a/2: each triangle is clipped to the cells it
// crosses, which is exact for the mesh (areas to rounding), and a panel is 2 x 2 cells. A
// contact is binned in its one cell and only the (at most 4) panels over a loaded cell are
// summed, so a step costs the contacts plus the loaded panels, not all panels.
#include <cstddef>
#include <vector>

#include "coupling/hull_contact.hpp"
#include "ship/hull_mesh.hpp"

namespace periship::coupling {

// Local ice pressure on a nominal contact area A (m^2), Pa: p = 7.4 A^-0.7 MPa, the spatial
// pressure-area curve of Masterson, D.M. and Frederking, R.M.W. (1993), Local contact pressures
// in ship/ice and structure/ice interactions, Cold Regions Science and Technology 21(2),
// 169-185, fitted to ship ramming and structure impact panel data; ISO 19906 (2010) takes it as
// the local design pressure for A up to 10 m^2 (its value there, 1.48 MPa, beyond).
double masterson_frederking_pressure(double area);

struct HullPanelOptions {
  std::vector<double> areas{0.5, 1.0, 2.0, 5.0, 10.0};  // nominal panel areas A, m^2
  // Panels with less hull surface than this fraction of A are skipped: a window that only
  // grazes the hull (past the stem, below the keel) would turn a few contacts into a pressure
  // over a sliver. 0 keeps every panel with surface.
  double min_area_fraction = 0.1;
  // The filter of the filtered panel force, in steps (<= 1: none): each panel's force averaged
  // over this many steps before the maximum over panels. It is taken in blocks of a eighth of
  // the width (a trailing average over whole blocks, evaluated at each block's end), so the
  // state is a few sums per cell, not a history.
  long filter_steps = 0;
};

struct HullPanel {
  int side = 0;                                                 // 0: y >= 0 (port), 1: y < 0 (starboard)
  double x_low = 0.0, x_high = 0.0, z_low = 0.0, z_high = 0.0;  // the window [x_low, x_high) x [z_low, z_high), m
  double area = 0.0;                                            // hull surface inside the window on its side, m^2
  bool kept = false;                                            // area >= min_area_fraction * A
};

// One panel size at one step: the most loaded kept panel, by force and by pressure.
struct PanelLoad {
  double force = 0.0;     // F_max, N
  long force_panel = -1;  // index into panels(size); -1 when no kept panel is loaded
  double pressure = 0.0;  // largest |sum of forces| / panel area, Pa
  long pressure_panel = -1;
};

// One panel size over the steps added so far.
struct PanelPeak {
  double nominal_area = 0.0;  // A, m^2
  double force = 0.0;         // max over time of F_max, N
  double force_time = 0.0;
  long force_panel = -1;
  double pressure = 0.0;  // max over time of F / panel area, Pa
  double pressure_time = 0.0;
  long pressure_panel = -1;
  double filtered_force = 0.0;  // max over time and panels of the panel force averaged over the filter, N
  double filtered_time = 0.0;   // the end of that average's window, s
  // The pressure-area curve's point: max_t F_max(A, t) / A, Pa.
  double nominal_pressure() const { return force / nominal_area; }
  double filtered_nominal_pressure() const { return filtered_force / nominal_area; }
};

class HullPanels {
 public:
  // mesh: the hull in the frame of the contacts' points (HullContact's body frame, whose
  // y = 0 is the centre plane: the centre of mass lies on it).
  explicit HullPanels(const ship::HullMesh& mesh, const HullPanelOptions& options = {});

  std::size_t sizes() const { return sizes_.size(); }
  double nominal_area(std::size_t k) const { return sizes_[k].nominal_area; }
  const std::vector<HullPanel>& panels(std::size_t k) const { return sizes_[k].panels; }

  // One step's contacts (points and forces on the hull in the mesh's frame): returns per size
  // this step's most loaded panels, and updates the run's peaks.
  const std::vector<PanelLoad>& add_step(double time, const std::vector<HullContactPoint>& contacts);
  const std::vector<PanelLoad>& last_step() const { return last_; }
  // The run's pressure-area curve: per size, the peaks so far.
  const std::vector<PanelPeak>& peaks() const { return peaks_; }
  // For checkpoints: the peaks and the filter's block sums as flat numbers, and back.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);
  // The filter's block and window, in steps (1 and 1 without a filter).
  long block_steps() const { return block_; }
  long window_blocks() const { return blocks_; }

 private:
  struct Size {
    double nominal_area = 0.0, cell = 0.0;  // A, and the cell side a/2
    double x0 = 0.0, z0 = 0.0;              // the cell grid's corner
    long nx = 0, nz = 0;                    // cells per side along x and z
    std::vector<double> cell_area;          // per cell (side, z, x)
    std::vector<HullPanel> panels;          // per panel (side, j, i): cells i-1..i by j-1..j
    std::vector<ship::Vec3> cell_force;     // this step's sum per cell (zero between steps)
    std::vector<std::size_t> loaded_cells;  // cells with a contact this step
    std::vector<std::size_t> panel_stamp;   // per panel: the last step that summed it
    std::vector<ship::Vec3> block_force;    // the filter: this block's sum per cell
    std::vector<ship::Vec3> ring;           // the last window_blocks() blocks' sums, block-major
  };
  void end_block(double time);
  std::size_t cell_of(const Size& s, const ship::Vec3& point) const;

  std::vector<Size> sizes_;
  std::vector<PanelLoad> last_;
  std::vector<PanelPeak> peaks_;
  std::size_t step_ = 0;
  long block_ = 1, blocks_ = 1;  // the filter: steps per block, blocks per window
  long in_block_ = 0, ring_at_ = 0, blocks_done_ = 0;
};

}  // namespace periship::coupling
