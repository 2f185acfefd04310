// Private to ISPH2::Filters (not wrapped, not installed): the simulation behind
// vtkISPH2Step. It owns the case, the input state, the live isph2::Simulation and a bounded
// least-recently-used cache of output states, and decides for a requested time whether to
// serve a cached state, continue, or restart (and from where).
#ifndef vtkISPH2StateRunner_h
#define vtkISPH2StateRunner_h

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"
#include "solver/simulation.hpp"

#include <cstdint>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace isph2vtk
{

/// What one request did.
struct AdvanceResult
{
  const isph2::ParticleSet* state = nullptr; ///< the state to output
  bool from_cache = false;                   ///< served without stepping
  bool restarted = false;                    ///< a new Simulation was built
  bool aborted = false;                      ///< the abort callback stopped the stepping
  std::int64_t steps = 0;                    ///< solver steps taken
  std::string failure;                       ///< NumericalFailure message, or ""
};

class StateRunner
{
public:
  /// Discards everything and starts over from `input` with `definition`.
  void Reset(const isph2::CaseDefinition& definition, isph2::ParticleSet input);
  bool IsReady() const { return this->Ready; }

  /// The state at time t (the first state with time >= t - dt/2). `progress` gets the
  /// fraction done after every step and returns true to abort. Throws what the core throws
  /// for inconsistent settings (std::invalid_argument); numerical failures are reported in
  /// the result, whose state is then the last good one.
  AdvanceResult AdvanceTo(double t, const std::function<bool(double)>& progress);

  /// Keeps at most `count` states (least recently used evicted).
  void SetCacheLimit(int count);
  int CachedStates() const { return static_cast<int>(this->Cache.size()); }
  std::size_t CacheBytes() const;
  const isph2::CaseDefinition& Definition() const { return this->Def; }

  /// Whether a Simulation built from a later state continues the run exactly: it does, with
  /// the first run's reference density, unless pistons move (their dummies' mirrors are
  /// found from the state given).
  static bool RestartIsExact(const isph2::CaseDefinition& def, const isph2::ParticleSet& s);

private:
  /// Half a step at s: the tolerance within which s is the state at a time.
  double HalfStep(const isph2::ParticleSet& s) const;
  bool Matches(const isph2::ParticleSet& s, double t) const;
  const isph2::ParticleSet* FindCached(double t);
  void Remember(const isph2::ParticleSet& s);
  void Restart(double t);

  bool Ready = false;
  isph2::CaseDefinition Def;
  isph2::ParticleSet Input;
  std::unique_ptr<isph2::Simulation> Sim;
  std::optional<double> ReferenceDensity; ///< of the run from Input, for exact restarts
  int CacheLimit = 16;
  std::map<std::int64_t, isph2::ParticleSet> Cache; ///< by step
  std::list<std::int64_t> Recency;                 ///< most recently used first
  std::int64_t FailedStep = -1; ///< the step that failed from the live state, -1: none
  std::string FailureMessage;
};

} // namespace isph2vtk

#endif
