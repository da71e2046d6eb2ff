// `umat`: runs an Abaqus-style UMAT (Fortran or C) from a shared library as a Tsuchi law.
// The adapter follows the Abaqus/Standard UMAT interface (docs/plugin-guide.md, "Using a
// UMAT"): the full argument list in order, NDI = 3 and NSHR = 1 (NTENS = 4) in plane strain or
// NSHR = 3 (NTENS = 6) in 3-D, or plane strain embedded in NTENS = 6 for UMATs that support 3-D
// only; components 11, 22, 33, 12, 13, 23 with engineering shear strains (gamma = 2 eps); the
// stress handed over already rotated by the core's Jaumann update and DROT for the UMAT's own
// tensor state; DFGRD0/DFGRD1; the hidden length argument of CMNAME. PNEWDT < 1 repeats the
// point's increment in smaller pieces. STATEV are the particle's state variables.
#include <dlfcn.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>

#include "tsuchi/abi.hpp"
#include "tsuchi/registry.hpp"
#include "tsuchi/shared_library.hpp"

namespace {

using namespace tsuchi;
namespace fs = std::filesystem;

// SUBROUTINE UMAT(STRESS, STATEV, DDSDDE, SSE, SPD, SCD, RPL, DDSDDT, DRPLDE, DRPLDT, STRAN,
//   DSTRAN, TIME, DTIME, TEMP, DTEMP, PREDEF, DPRED, CMNAME, NDI, NSHR, NTENS, NSTATV, PROPS,
//   NPROPS, COORDS, DROT, PNEWDT, CELENT, DFGRD0, DFGRD1, NOEL, NPT, LAYER, KSPT, JSTEP, KINC)
// with CHARACTER*80 CMNAME, whose length gfortran passes as a trailing size_t.
using UmatFunction = void (*)(double* stress, double* statev, double* ddsdde, double* sse,
                              double* spd, double* scd, double* rpl, double* ddsddt, double* drplde,
                              double* drpldt, double* stran, double* dstran, double* time,
                              double* dtime, double* temp, double* dtemp, double* predef,
                              double* dpred, char* cmname, int* ndi, int* nshr, int* ntens,
                              int* nstatv, double* props, int* nprops, double* coords, double* drot,
                              double* pnewdt, double* celent, double* dfgrd0, double* dfgrd1,
                              int* noel, int* npt, int* layer, int* kspt, int* jstep, int* kinc,
                              std::size_t cmname_length);

constexpr int kNameLength = 80;  // CHARACTER*80 CMNAME
// Abaqus component k (11, 22, 33, 12, 13, 23) in Tsuchi's Voigt order; plane strain uses the
// first four.
constexpr int kAbaqusToVoigt[6] = {XX, YY, ZZ, XY, XZ, YZ};

struct LibraryCloser {
  void operator()(void* handle) const {
    if (handle) dlclose(handle);
  }
};

// The parameters, each declared once: the schema, and the handles the constructor reads by.
struct Parameters {
  Schema schema;
  Parameter<std::string> library =
      schema
          .string("library",
                  "the UMAT's shared library (.so), absolute or relative to the scenario file")
          .loads_code();
  Parameter<std::string> symbol =
      schema.string("symbol", "the UMAT's symbol in the library").fallback(std::string("umat_"));
  Parameter<std::vector<double>> props =
      schema.real_list("props", "", "PROPS(1..NPROPS), as the UMAT documents them")
          .fallback(std::vector<double>{});
  Parameter<long> state_variables =
      schema.integer("state_variables", "NSTATV: state variables per point (kept per particle)")
          .at_least(0)
          .at_most(10000)
          .fallback(0L);
  Parameter<std::vector<double>> initial_state =
      schema.real_list("initial_state", "", "initial STATEV values (default: zeros)").optional();
  Parameter<std::string> cmname =
      schema
          .string("cmname", "CMNAME handed to the UMAT (default: the material's name, in capitals)")
          .fallback(std::string(""));
  Parameter<long> ntens =
      schema
          .integer(
              "ntens",
              "4 (plane strain) or 6 (3-D; plane strain embedded for 3-D-only UMATs); default: "
              "4 in 2-D, 6 in 3-D")
          .optional();
  Parameter<bool> thread_safe =
      schema
          .boolean("thread_safe",
                   "the UMAT may run on several threads at once (no SAVE or COMMON state); false "
                   "calls it one point at a time")
          .fallback(false);
  Parameter<long> max_substeps =
      schema
          .integer("max_substeps",
                   "PNEWDT < 1 divides a point's increment; the pieces may become 1/max_substeps "
                   "of it at the smallest")
          .at_least(1)
          .at_most(1e6)
          .fallback(64L);
  Parameter<double> wave_modulus =
      schema
          .real(
              "wave_modulus", "Pa",
              "p-wave modulus for the first time step (default: the largest direct term of DDSDDE "
              "at zero stress)")
          .above(0.0)
          .optional();
};
const Parameters& parameters() {
  static const Parameters declared;
  return declared;
}

class Umat final : public ConstitutiveLaw {
 public:
  explicit Umat(const ParameterSet& p)
      : material_(p.owner.empty() ? "?" : p.owner), symbol_(p[parameters().symbol]) {
    if (p[parameters().library].empty())
      p.fail(parameters().library, "is empty: give the UMAT's .so file");
    library_ = resolve_library(p);
    // p.fail writes "parameter 'name' " before this
    const std::string context = "of material '" + material_ + "' (UMAT " + library_ + "): ";
    if (p.run_code)
      open_library(p, context);
    else  // tsuchi check: the file is read, nothing in it runs
      inspect_library(p, context);
    props_ = p[parameters().props];
    state_count_ = static_cast<int>(p[parameters().state_variables]);
    initial_state_.assign(state_count_, 0.0);
    if (p.has(parameters().initial_state)) {
      initial_state_ = p[parameters().initial_state];
      if (static_cast<int>(initial_state_.size()) != state_count_)
        p.fail(parameters().initial_state, context + "needs one value per state variable (" +
                                               std::to_string(state_count_) + ")");
    }
    cmname_ = p[parameters().cmname].empty() ? material_ : p[parameters().cmname];
    for (char& c : cmname_) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (cmname_.size() > kNameLength)
      p.fail(parameters().cmname, context + "longer than 80 characters");
    if (p.has(parameters().ntens)) {
      ntens_ = static_cast<int>(p[parameters().ntens]);
      if (ntens_ != 4 && ntens_ != 6)
        p.fail(parameters().ntens,
               context +
                   "must be 4 (plane strain: 11, 22, 33, 12) or 6 (3-D, or plane "
                   "strain embedded for UMATs that support 3-D only)");
      if (ntens_ == 4 && p.dimension == 3)
        p.fail(parameters().ntens,
               context + "4 is plane strain; a 3-D scenario needs 6 (or leave ntens out)");
    }
    thread_safe_ = p[parameters().thread_safe];
    max_substeps_ = static_cast<int>(p[parameters().max_substeps]);
    if (p.has(parameters().wave_modulus)) {
      initial_modulus_ = p[parameters().wave_modulus];
    } else if (!p.run_code) {
      initial_modulus_ = NAN;  // the UMAT's own stiffness is asked for at the run
    } else {  // ask the UMAT: its DDSDDE for a zero increment from the unstressed state
      const int dimension = p.dimension == 0 ? 3 : p.dimension;
      Point point{};
      point.dtime = 1.0;
      for (int a = 0; a < 3; ++a) point.drot[a * 4] = point.dfgrd0[a * 4] = point.dfgrd1[a * 4] = 1;
      std::vector<double> state = initial_state_;
      double ddsdde[36] = {};
      double pnewdt = 1e36;
      call(point, state.data(), ddsdde, ntens_for(dimension), 1, 0, pnewdt);
      initial_modulus_ = wave_modulus(ddsdde, ntens_for(dimension));
      if (!(initial_modulus_ > 0.0) || !std::isfinite(initial_modulus_))
        p.fail(parameters().library, context +
                                         "DDSDDE of a zero increment from zero stress gives no "
                                         "stiffness; give the p-wave modulus as wave_modulus [Pa]");
    }
  }

  std::vector<StateVariable> state_variables() const override {
    std::vector<StateVariable> vars;
    for (int k = 0; k < state_count_; ++k)
      vars.push_back({"statev_" + std::to_string(k + 1), initial_state_[k],
                      "STATEV(" + std::to_string(k + 1) + ") of the UMAT", ""});  // unit unknown
    return vars;
  }
  double initial_wave_modulus() const override { return initial_modulus_; }
  bool needs_deformation_gradient() const override { return true; }
  std::vector<std::string> code_files() const override {
    Dl_info where{};  // the file the dynamic loader took (a bare name is searched for)
    if (umat_ && dladdr(reinterpret_cast<void*>(umat_), &where) != 0 && where.dli_fname)
      return {where.dli_fname};
    return {library_};
  }
  std::string checkpoint_obstacle() const override {
    return thread_safe_ ? ""
                        : describe() +
                              " may keep state in SAVE or COMMON data, which a checkpoint cannot "
                              "hold; if it keeps none, say so with thread_safe: true";
  }

  void update(MaterialPointBatch& b) const override {
    // one call at a time of every UMAT that is not thread-safe, whichever material (two
    // materials may share a library, and so its SAVE and COMMON data)
    std::unique_lock<std::mutex> serial(serial_mutex(), std::defer_lock);
    if (!thread_safe_) serial.lock();
    const int ntens = ntens_for(b.dimension);
    if (ntens == 4 && b.dimension == 3) {
      b.failed = 0;
      b.failure = describe() + ": ntens 4 is plane strain but this is a 3-D point; use 6";
      return;
    }
    double modulus = initial_modulus_;
    for (Index i = 0; i < b.count; ++i) {
      Point point = point_at(b, i, ntens);
      double* stress = &b.stress[i * kVoigt];
      for (int k = 0; k < ntens; ++k) point.stress[k] = stress[kAbaqusToVoigt[k]];
      double ddsdde[36] = {};
      std::string why;
      if (!integrate(point, &b.state[i * state_count_], ddsdde, ntens, b.first_point + i + 1,
                     static_cast<int>(b.step + 1), why)) {
        b.failed = i;
        b.failure = describe() + ": " + why;
        return;
      }
      for (int k = 0; k < ntens; ++k) stress[kAbaqusToVoigt[k]] = point.stress[k];
      const double m = wave_modulus(ddsdde, ntens);
      if (std::isfinite(m)) modulus = std::max(modulus, m);
    }
    b.max_wave_modulus = modulus;
  }

 private:
  // One point's increment in the UMAT's layout (Fortran arrays are column-major).
  void open_library(const ParameterSet& p, const std::string& context) {
    dlerror();
    handle_.reset(dlopen(library_.c_str(), RTLD_NOW | RTLD_LOCAL));  // helpers stay private
    if (!handle_) {
      const char* why = dlerror();
      p.fail(parameters().library,
             context + "the library cannot be loaded (" + std::string(why ? why : "?") +
                 "); give its path, absolute or relative to the scenario file");
    }
    dlerror();
    umat_ = reinterpret_cast<UmatFunction>(dlsym(handle_.get(), symbol_.c_str()));
    if (!umat_) p.fail(parameters().symbol, context + no_symbol_text());
  }

  // What open_library checks, from the file alone. A bare name (libumat.so) that is not beside
  // the scenario is the dynamic loader's to find at the run (LD_LIBRARY_PATH, its cache,
  // RUNPATH): check does not guess where. Only if this process has it already (libc, libm)
  // is its symbol looked up, which runs nothing new; otherwise it is left to the run.
  void inspect_library(const ParameterSet& p, const std::string& context) {
    const std::string& file = library_;
    if (!fs::path(file).has_parent_path()) {
      std::unique_ptr<void, LibraryCloser> loaded(dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD));
      if (loaded && !dlsym(loaded.get(), symbol_.c_str()))
        p.fail(parameters().symbol, context + no_symbol_text());
      return;
    }
    const LibraryInspection look = inspect_shared_library(file, symbol_);
    if (look.problem == LibraryProblem::no_symbol)
      p.fail(parameters().symbol, context + no_symbol_text());
    if (look.problem != LibraryProblem::none && look.problem != LibraryProblem::no_symbols)
      p.fail(parameters().library,
             context + "the library cannot be loaded: " + file + " " + look.text +
                 "; give its path, absolute or relative to the scenario file");
  }

  std::string no_symbol_text() const {
    return "the library has no symbol '" + symbol_ +
           "' (gfortran names SUBROUTINE UMAT 'umat_', a C function 'umat' is 'umat'; `nm -D` "
           "lists what the library has)";
  }

  struct Point {
    double stress[6], stran[6], dstran[6], drot[9], dfgrd0[9], dfgrd1[9], coords[3];
    double time, dtime, celent;
  };

  static std::string resolve_library(const ParameterSet& p) {
    fs::path path(p[parameters().library]);
    const std::string scenario = p.where(parameters().library.name).file;
    if (path.is_relative() && !scenario.empty()) {
      const fs::path beside = fs::path(scenario).parent_path() / path;
      if (fs::exists(beside) || path.has_parent_path()) path = beside;
    }
    return path.lexically_normal().string();  // a bare name not found there: dlopen searches
  }

  static std::mutex& serial_mutex() {
    static std::mutex m;
    return m;
  }

  // "UMAT <library> (<symbol>)": the start of every run-time failure message
  std::string describe() const { return "UMAT " + library_ + " (" + symbol_ + ")"; }
  int ntens_for(int dimension) const { return ntens_ ? ntens_ : dimension == 2 ? 4 : 6; }

  // The largest diagonal term of DDSDDE's direct block: the p-wave modulus for the time step.
  static double wave_modulus(const double* ddsdde, int ntens) {
    double m = 0.0;
    for (int k = 0; k < 3; ++k) m = std::max(m, ddsdde[k * (ntens + 1)]);
    return m;
  }

  static Point point_at(const MaterialPointBatch& b, Index i, int ntens) {
    Point point{};
    for (int k = 0; k < ntens; ++k) {
      const int v = kAbaqusToVoigt[k];
      const double factor = v >= 3 ? 2.0 : 1.0;  // engineering shear strains
      point.stran[k] = factor * (b.strain ? b.strain[i * kVoigt + v] : 0.0);
      point.dstran[k] = factor * b.strain_increment[i * kVoigt + v];
    }
    // DROT: the rotation increment of W dt by the Hughes-Winget formula, as Abaqus forms it.
    const double* w = &b.rotation_increment[i * kSpin];
    Eigen::Matrix3d W;
    W << 0.0, w[2], w[1], -w[2], 0.0, w[0], -w[1], -w[0], 0.0;
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d R = (I - 0.5 * W).inverse() * (I + 0.5 * W);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        point.drot[r + 3 * c] = R(r, c);
        point.dfgrd0[r + 3 * c] =
            b.deformation_gradient_old ? b.deformation_gradient_old[i * 9 + r * 3 + c] : r == c;
        point.dfgrd1[r + 3 * c] =
            b.deformation_gradient ? b.deformation_gradient[i * 9 + r * 3 + c] : r == c;
      }
    for (int d = 0; d < b.dimension && b.position; ++d)
      point.coords[d] = b.position[i * b.dimension + d];
    point.time = b.time;
    point.dtime = b.dt;
    point.celent = b.cell_size;  // the grid's cell size (0 in element tests: no grid)
    return point;
  }

  // The point's increment, repeated in pieces while the UMAT asks for PNEWDT < 1.
  bool integrate(Point& point, double* state, double* ddsdde, int ntens, Index element,
                 int increment, std::string& why) const {
    const Point whole = point;
    thread_local std::vector<double> state_at_start, state_before;  // no allocation per call
    state_at_start.assign(state, state + state_count_);
    double done = 0.0, piece = 1.0;
    const double smallest = 1.0 / max_substeps_;
    while (done < 1.0) {  // each accepted piece is at least `smallest` (or the remainder)
      piece = std::min(piece, 1.0 - done);
      Point sub = point;  // its stress: the state reached so far
      for (int k = 0; k < ntens; ++k) {
        sub.stran[k] = whole.stran[k] + done * whole.dstran[k];
        sub.dstran[k] = piece * whole.dstran[k];
      }
      for (int k = 0; k < 9; ++k) {
        const double change = whole.dfgrd1[k] - whole.dfgrd0[k];
        sub.dfgrd0[k] = whole.dfgrd0[k] + done * change;
        sub.dfgrd1[k] = whole.dfgrd0[k] + (done + piece) * change;
        if (done > 0.0) sub.drot[k] = k % 4 == 0;  // the rotation belongs to the first piece
      }
      sub.time = whole.time + done * whole.dtime;
      sub.dtime = piece * whole.dtime;
      state_before.assign(state, state + state_count_);
      double pnewdt = 1e36;  // "a large value", as Abaqus sets it
      std::fill(ddsdde, ddsdde + ntens * ntens, 0.0);
      call(sub, state, ddsdde, ntens, element, increment, pnewdt);
      if (!(pnewdt >= 1.0)) {  // below 1 (or NaN): discard the call, try a smaller piece
        std::copy(state_before.begin(), state_before.end(), state);
        if (piece <= smallest * (1.0 + 1e-12)) {
          std::copy(state_at_start.begin(), state_at_start.end(), state);
          std::ostringstream msg;
          msg << "asked for PNEWDT = " << pnewdt << " for a piece of " << piece
              << " of the increment, the smallest max_substeps " << max_substeps_
              << " allows; reduce the time step (time.courant) or raise max_substeps";
          why = msg.str();
          return false;
        }
        const double factor = std::isnan(pnewdt) ? 0.1 : std::clamp(pnewdt, 0.1, 0.9);
        piece = std::max(piece * factor, smallest);
        continue;
      }
      for (int k = 0; k < ntens; ++k)
        if (!std::isfinite(sub.stress[k])) {
          why = "returned a non-finite stress (component " + std::to_string(k + 1) +
                " of NTENS = " + std::to_string(ntens) + ")";
          return false;
        }
      for (int k = 0; k < state_count_; ++k)
        if (!std::isfinite(state[k])) {
          why = "returned a non-finite STATEV(" + std::to_string(k + 1) + ")";
          return false;
        }
      std::copy(sub.stress, sub.stress + 6, point.stress);
      done = piece >= 1.0 - done - 1e-12 ? 1.0 : done + piece;
    }
    return true;
  }

  // One call with the full Abaqus argument list. Unused outputs go to scratch.
  void call(Point& point, double* state, double* ddsdde, int ntens, Index element, int increment,
            double& pnewdt) const {
    double sse = 0.0, spd = 0.0, scd = 0.0, rpl = 0.0, drpldt = 0.0;
    double ddsddt[6] = {}, drplde[6] = {};
    double time[2] = {point.time, point.time};  // step time = total time (one analysis step)
    double temp = 0.0, dtemp = 0.0, predef[1] = {}, dpred[1] = {};
    char cmname[kNameLength];
    std::memset(cmname, ' ', kNameLength);
    std::memcpy(cmname, cmname_.data(), cmname_.size());
    int ndi = 3, nshr = ntens - 3, nstatv = state_count_, nprops = static_cast<int>(props_.size());
    // NPROPS or NSTATV = 0: arrays of one NaN (Fortran's dummy arrays must point somewhere), so
    // that a UMAT reading PROPS(1) or STATEV(1) anyway computes NaN and is named for it
    double no_props = NAN, no_state = NAN;
    double* props = nprops > 0 ? const_cast<double*>(props_.data()) : &no_props;
    double* statev = nstatv > 0 ? state : &no_state;
    int noel = static_cast<int>(element), npt = 1, layer = 1, kspt = 1, kinc = increment;
    int jstep[4] = {1, 0, 1, 0};  // step 1; NLGEOM on (the core rotates and supplies F)
    umat_(point.stress, statev, ddsdde, &sse, &spd, &scd, &rpl, ddsddt, drplde, &drpldt,
          point.stran, point.dstran, time, &point.dtime, &temp, &dtemp, predef, dpred, cmname, &ndi,
          &nshr, &ntens, &nstatv, props, &nprops, point.coords, point.drot, &pnewdt, &point.celent,
          point.dfgrd0, point.dfgrd1, &noel, &npt, &layer, &kspt, jstep, &kinc, kNameLength);
  }

  std::string material_, symbol_, library_, cmname_;
  std::unique_ptr<void, LibraryCloser> handle_;
  UmatFunction umat_ = nullptr;
  std::vector<double> props_, initial_state_;
  int state_count_ = 0, ntens_ = 0, max_substeps_ = 64;
  bool thread_safe_ = false;
  double initial_modulus_ = 0.0;
};

}  // namespace

TSUCHI_PLUGIN("umat", registry) {
  registry.add_law<Umat>("umat",
                         "An Abaqus-style UMAT (Fortran or C) from a shared library, "
                         "following the Abaqus argument conventions",
                         parameters().schema);
}
