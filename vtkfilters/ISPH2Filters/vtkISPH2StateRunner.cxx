#include "vtkISPH2StateRunner.h"

#include "vtkISPH2StateConversion.h"

#include <algorithm>

namespace isph2vtk
{

void StateRunner::Reset(const isph2::CaseDefinition& definition, isph2::ParticleSet input)
{
  this->Def = definition;
  this->Input = std::move(input);
  this->Sim.reset();
  this->ReferenceDensity.reset();
  this->Cache.clear();
  this->Recency.clear();
  this->FailedStep = -1;
  this->FailureMessage.clear();
  this->Ready = true;
}

bool StateRunner::RestartIsExact(const isph2::CaseDefinition&, const isph2::ParticleSet& s)
{
  return std::find(s.kind.begin(), s.kind.end(), isph2::Kind::Piston) == s.kind.end();
}

double StateRunner::HalfStep(const isph2::ParticleSet& s) const
{
  // An adaptive run's steps vary: half of the state's own (its steps land on the output
  // times exactly, so a state at an animation time on that grid is found).
  return 0.5 * (this->Def.time.adaptive && s.dt > 0.0 ? s.dt : this->Def.time.dt);
}

bool StateRunner::Matches(const isph2::ParticleSet& s, double t) const
{
  const double half = this->HalfStep(s);
  return s.time >= t - half && s.time < t + half;
}

const isph2::ParticleSet* StateRunner::FindCached(double t)
{
  for (auto& [step, state] : this->Cache)
  {
    if (this->Matches(state, t))
    {
      this->Recency.remove(step);
      this->Recency.push_front(step);
      return &state;
    }
  }
  return nullptr;
}

void StateRunner::Remember(const isph2::ParticleSet& s)
{
  if (this->CacheLimit <= 0)
  {
    return;
  }
  this->Recency.remove(s.step);
  this->Recency.push_front(s.step);
  this->Cache.insert_or_assign(s.step, s);
  this->SetCacheLimit(this->CacheLimit);
}

void StateRunner::SetCacheLimit(int count)
{
  this->CacheLimit = std::max(count, 0);
  while (static_cast<int>(this->Cache.size()) > this->CacheLimit)
  {
    this->Cache.erase(this->Recency.back());
    this->Recency.pop_back();
  }
}

std::size_t StateRunner::CacheBytes() const
{
  std::size_t bytes = 0;
  for (const auto& entry : this->Cache)
  {
    bytes += StateBytes(entry.second);
  }
  return bytes;
}

void StateRunner::Restart(double t)
{
  // Latest cached state before t, when starting from it continues the run bit for bit.
  const isph2::ParticleSet* start = &this->Input;
  for (const auto& entry : this->Cache)
  {
    const isph2::ParticleSet& s = entry.second;
    if (s.time < t - this->HalfStep(s) && s.time > start->time && RestartIsExact(this->Def, s))
    {
      start = &s;
    }
  }
  this->Sim.reset(); // free the old solver before building the new one
  if (start == &this->Input || !this->ReferenceDensity)
  {
    this->Sim = std::make_unique<isph2::Simulation>(this->Def, *start);
    this->ReferenceDensity = this->Sim->referenceDensity();
  }
  else
  {
    this->Sim = std::make_unique<isph2::Simulation>(this->Def, *start, *this->ReferenceDensity);
  }
}

AdvanceResult StateRunner::AdvanceTo(double t, const std::function<bool(double)>& progress)
{
  AdvanceResult r;
  if (t < this->Input.time + this->HalfStep(this->Input))
  {
    r.state = &this->Input; // at or before the start: the input itself
    r.from_cache = true;
    return r;
  }
  if ((r.state = this->FindCached(t)))
  {
    r.from_cache = true;
    return r;
  }
  if (!this->Sim || this->Sim->state().time >= t + this->HalfStep(this->Sim->state()))
  {
    this->Restart(t);
    r.restarted = true;
  }
  const double start = this->Sim->state().time;
  while (this->Sim->state().time < t - this->HalfStep(this->Sim->state()))
  {
    if (this->FailedStep >= 0 && this->Sim->state().step + 1 == this->FailedStep)
    {
      r.failure = this->FailureMessage; // deterministic: it would fail again
      break;
    }
    try
    {
      this->Sim->step();
    }
    catch (const isph2::NumericalFailure& f)
    {
      this->FailedStep = f.step;
      this->FailureMessage = f.what();
      r.failure = this->FailureMessage;
      break;
    }
    ++r.steps;
    if (progress && progress((this->Sim->state().time - start) / (t - start)))
    {
      r.aborted = true;
      break;
    }
  }
  r.state = &this->Sim->state();
  if (!r.aborted && r.failure.empty())
  {
    this->Remember(*r.state);
  }
  return r;
}

} // namespace isph2vtk
