// vtkISPH2Step: time steps, exactness (t1 then t2 == t2; the same as the core run
// directly), the state cache, restarts on changes, numerical failures.
#include "state_support.hpp"

#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"
#include "settings/scheme_settings.hpp"
#include "solver/simulation.hpp"

#include <vtkInformation.h>
#include <vtkStreamingDemandDrivenPipeline.h>

using isph2test::ErrorCatcher;
using isph2test::hydrostaticSource;
using isph2test::outputAt;
using isph2test::requireIdentical;
using isph2test::stepOn;

TEST_CASE("step: announces the case's output times, or its own", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  st->UpdateInformation();
  vtkInformation* info = st->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  REQUIRE(info->Has(SDDP::TIME_STEPS()));
  CHECK(info->Length(SDDP::TIME_STEPS()) == 41); // 0 to 2 s every 0.05 s
  CHECK(info->Get(SDDP::TIME_RANGE())[1] == Approx(2.0));
  st->SetOutputInterval(0.1);
  st->SetEndTime(0.5);
  st->UpdateInformation();
  CHECK(info->Length(SDDP::TIME_STEPS()) == 6);
  CHECK(info->Get(SDDP::TIME_STEPS())[5] == Approx(0.5));
}

TEST_CASE("step: defaults", "[vtk][step]") {
  vtkNew<vtkISPH2Step> st;
  CHECK(st->GetCaseFile() == nullptr);
  CHECK(st->GetMaxCachedStates() == 16);
  CHECK(st->GetOutputInterval() == 0.0);
  CHECK(st->GetEndTime() == 0.0);
  CHECK(std::string(st->GetPpeLaplacianAsString()) == "case");
  st->SetSurfaceMethod(1);
  CHECK(std::string(st->GetSurfaceMethodAsString()) == "marrone+det");
  st->SetLinearSolver(2);
  CHECK(std::string(st->GetLinearSolverAsString()) == "umfpack");
}

TEST_CASE("step: every scheme part the case files know is selectable, in the core's order",
          "[vtk][step]") {
  vtkNew<vtkISPH2Step> st;
  for (int v = 0; v <= 3; ++v) {
    st->SetPpeLaplacian(v);
    CHECK(st->GetPpeLaplacianAsString() == isph2::name(static_cast<isph2::PpeLaplacian>(v)));
  }
  for (int v = 0; v <= 7; ++v) {
    st->SetDivergence(v);
    CHECK(st->GetDivergenceAsString() == isph2::name(static_cast<isph2::DivergenceForm>(v)));
  }
  for (int v = 0; v <= 4; ++v) {
    st->SetGradientKernel(v);
    CHECK(st->GetGradientKernelAsString() == isph2::name(static_cast<isph2::GradientKernel>(v)));
  }
  for (int v = 0; v <= 2; ++v) {
    st->SetProjection(v);
    CHECK(st->GetProjectionAsString() == isph2::name(static_cast<isph2::ProjectionForm>(v)));
  }
  for (int v = 0; v <= 1; ++v) {
    st->SetNoiseDampingForm(v);
    CHECK(st->GetNoiseDampingFormAsString() ==
          isph2::name(static_cast<isph2::NoiseDampingForm>(v)));
  }
  st->SetGradientKernel(99); // clamped to the last one, not past the names
  CHECK(std::string(st->GetGradientKernelAsString()) == "sbp");
}

TEST_CASE("step: stepping to t1 then t2 equals stepping straight to t2, bit for bit",
          "[vtk][step]") {
  auto sa = hydrostaticSource(0.05);
  auto a = stepOn(sa);
  outputAt(a.Get(), 0.05);
  auto viaT1 = outputAt(a.Get(), 0.1);
  auto sb = hydrostaticSource(0.05);
  auto b = stepOn(sb);
  auto straight = outputAt(b.Get(), 0.1);
  CHECK(isph2test::fieldValue(straight, "step") == 100);
  requireIdentical(viaT1, straight);
  CHECK(a->GetNumberOfStepsTaken() == 100);
  CHECK(a->GetNumberOfRestarts() == 1);
}

TEST_CASE("step: an adaptive dt lands exactly on the filter's animation times", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  st->AddSetting("time.dt=adaptive");
  st->SetOutputInterval(0.03); // not the case's 0.05 s: the steps land on the filter's grid
  auto out = outputAt(st.Get(), 3 * 0.03);
  CHECK(isph2test::fieldValue(out, "time") == 3 * 0.03);
  CHECK(isph2test::fieldValue(out, "step") < 90); // a fixed 1e-3 s would take 90
}

TEST_CASE("step: the VTK path runs exactly what the core runs", "[vtk][step]") {
  isph2::CaseOverrides o;
  o.sets = {"resolution.dx=0.05"};
  const isph2::CaseDefinition def = isph2::loadCase(ISPH2_TEST_CASES_DIR "/hydrostatic.toml", o);
  isph2::Simulation sim(def, isph2::buildParticles(def));
  for (int i = 0; i < 50; ++i)
    sim.step();
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  auto out = outputAt(st.Get(), 0.05);
  const isph2::ParticleSet& core = sim.state();
  REQUIRE(out->GetNumberOfPoints() == static_cast<vtkIdType>(core.size()));
  vtkDataArray* p = out->GetPointData()->GetArray("pressure");
  vtkDataArray* v = out->GetPointData()->GetArray("velocity");
  for (std::size_t i = 0; i < core.size(); ++i) {
    double x[3];
    out->GetPoint(static_cast<vtkIdType>(i), x);
    REQUIRE(x[0] == core.position[i].x());
    REQUIRE(x[1] == core.position[i].y());
    REQUIRE(p->GetComponent(static_cast<vtkIdType>(i), 0) == core.pressure[i]);
    REQUIRE(v->GetComponent(static_cast<vtkIdType>(i), 1) == core.velocity[i].y());
  }
  CHECK(isph2test::fieldValue(out, "time") == core.time);
}

TEST_CASE("step: the core restarts exactly from a copy of its state", "[vtk][step][core]") {
  // vtkISPH2Step relies on this to restart from a cached state: the solver carries nothing
  // but the particle set between steps (without alpha and pistons).
  for (const char* file : {"/hydrostatic.toml", "/rotating_square.toml"}) {
    INFO(file);
    isph2::CaseOverrides o;
    o.sets = {"resolution.dx=0.05"};
    const isph2::CaseDefinition def = isph2::loadCase(std::string(ISPH2_TEST_CASES_DIR) + file, o);
    isph2::Simulation run(def, isph2::buildParticles(def));
    for (int i = 0; i < 20; ++i)
      run.step();
    isph2::Simulation restarted(def, run.state());
    for (int i = 0; i < 20; ++i) {
      run.step();
      restarted.step();
    }
    REQUIRE(run.state().position == restarted.state().position);
    REQUIRE(run.state().velocity == restarted.state().velocity);
    REQUIRE(run.state().pressure == restarted.state().pressure);
    REQUIRE(run.state().free_surface == restarted.state().free_surface);
    REQUIRE(run.state().time == restarted.state().time);
  }
}

TEST_CASE("step: going back to a computed frame is served from the cache", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  auto first = outputAt(st.Get(), 0.05);
  outputAt(st.Get(), 0.1);
  const vtkIdType steps = st->GetNumberOfStepsTaken();
  CHECK(steps == 100);
  CHECK(st->GetNumberOfCachedStates() == 2);
  auto again = outputAt(st.Get(), 0.05);
  CHECK(st->GetNumberOfStepsTaken() == steps); // no step taken
  CHECK(st->GetNumberOfCacheHits() == 1);
  requireIdentical(first, again);
  // Forward again from the live simulation.
  outputAt(st.Get(), 0.15);
  CHECK(st->GetNumberOfStepsTaken() == steps + 50);
  CHECK(st->GetNumberOfRestarts() == 1);
  // Memory: about 98 bytes per particle and state.
  const double perParticle = static_cast<double>(st->GetCacheMemoryBytes()) /
                             (st->GetNumberOfCachedStates() * first->GetNumberOfPoints());
  CHECK(perParticle == Approx(98.0).epsilon(0.1));
}

TEST_CASE("step: an uncached earlier time restarts from the latest cached state before it",
          "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  outputAt(st.Get(), 0.05);
  outputAt(st.Get(), 0.1);
  auto mid = outputAt(st.Get(), 0.075); // behind the live run, not cached: from t = 0.05
  CHECK(st->GetNumberOfRestarts() == 2);
  CHECK(st->GetNumberOfStepsTaken() == 100 + 25);
  auto s2 = hydrostaticSource(0.05);
  auto straight = stepOn(s2);
  requireIdentical(mid, outputAt(straight.Get(), 0.075));
}

TEST_CASE("step: with no cache, going back restarts from the input", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  st->SetMaxCachedStates(0);
  outputAt(st.Get(), 0.1);
  outputAt(st.Get(), 0.05);
  CHECK(st->GetNumberOfStepsTaken() == 150);
  CHECK(st->GetNumberOfCachedStates() == 0);
  CHECK(st->GetNumberOfCacheHits() == 0);
}

TEST_CASE("step: re-executing the pipeline gives identical results", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  auto first = outputAt(st.Get(), 0.05);
  st->Modified(); // re-executes; the effective case is the same, so no restart
  auto second = outputAt(st.Get(), 0.05);
  requireIdentical(first, second);
  CHECK(st->GetNumberOfRestarts() == 1);
  s->Modified(); // a new input (same content): the run starts over, with the same result
  auto third = outputAt(st.Get(), 0.05);
  requireIdentical(first, third);
  CHECK(st->GetNumberOfRestarts() == 2);
}

TEST_CASE("step: changing a scheme parameter restarts the run", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  auto isph2 = outputAt(st.Get(), 0.05);
  st->SetPressureGradient(1); // symmetric
  auto symmetric = outputAt(st.Get(), 0.05);
  CHECK(st->GetNumberOfRestarts() == 2);
  CHECK(st->GetNumberOfStepsTaken() == 100);
  CHECK(st->GetNumberOfCacheHits() == 0);
  vtkDataArray* a = isph2->GetPointData()->GetArray("pressure");
  vtkDataArray* b = symmetric->GetPointData()->GetArray("pressure");
  bool differs = false;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    differs = differs || a->GetComponent(i, 0) != b->GetComponent(i, 0);
  CHECK(differs);
  st->SetPressureGradient(vtkISPH2Step::FROM_CASE);
  requireIdentical(isph2, outputAt(st.Get(), 0.05));
  st->SetOutputInterval(0.01); // times only: no restart
  outputAt(st.Get(), 0.05);
  CHECK(st->GetNumberOfRestarts() == 3);
}

TEST_CASE("step: a numerical failure is an error with the core's message and the last good "
          "state is the output", "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  // 500 rad/s: 100 m/s at the corners, far beyond the CFL limit of dt at the first step.
  s->AddSetting("initial.velocity=rigid_rotation");
  s->AddSetting("initial.omega=500");
  s->AddSetting("initial.pressure=zero");
  auto st = stepOn(s);
  auto catcher = vtkSmartPointer<ErrorCatcher>::New();
  st->AddObserver(vtkCommand::ErrorEvent, catcher);
  auto out = outputAt(st.Get(), 0.05);
  CHECK(catcher->count == 1);
  CHECK_THAT(catcher->last, Catch::Contains("numerical failure (CFL) at step 1") &&
                                Catch::Contains("last good state (step 0"));
  REQUIRE(out->GetNumberOfPoints() == s->GetNumberOfParticles());
  CHECK(isph2test::fieldValue(out, "step") == 0);
  // Asking again reports the same failure without re-running it.
  st->UpdateTimeStep(0.1);
  CHECK(catcher->count == 2);
  CHECK(st->GetNumberOfStepsTaken() == 0);
}

namespace {
/// Counts ProgressEvents and aborts the algorithm at the `abortAt`-th one (0: never).
class ProgressCounter : public vtkCommand {
public:
  static ProgressCounter* New() { return new ProgressCounter; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override {
    ++count;
    last = *static_cast<double*>(callData);
    if (abortAt > 0 && count == abortAt)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
  int count = 0, abortAt = 0;
  double last = 0.0;
};
} // namespace

TEST_CASE("step: progress is reported per step, and an abort stops at the current step",
          "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  auto progress = vtkSmartPointer<ProgressCounter>::New();
  st->AddObserver(vtkCommand::ProgressEvent, progress);
  outputAt(st.Get(), 0.05);
  CHECK(progress->count >= 50);
  CHECK(progress->last == Approx(1.0));

  progress->count = 0;
  progress->abortAt = 10;
  auto warnings = vtkSmartPointer<ErrorCatcher>::New();
  st->AddObserver(vtkCommand::WarningEvent, warnings);
  st->UpdateTimeStep(0.1); // VTK empties the output of an aborted execution
  CHECK_THAT(warnings->last, Catch::Contains("aborted at step"));
  const vtkIdType stoppedAt = st->GetNumberOfStepsTaken();
  CHECK(stoppedAt > 50);
  CHECK(stoppedAt < 100);
  progress->abortAt = 0;
  st->SetAbortExecute(0);
  auto resumed = outputAt(st.Get(), 0.1); // continues from where it stopped
  CHECK(isph2test::fieldValue(resumed, "step") == 100);
  CHECK(st->GetNumberOfStepsTaken() == 100);
}

TEST_CASE("step: with the density-invariance term, going back restarts exactly from the "
          "cache",
          "[vtk][step]") {
  // The conventional preset's alpha > 0: the restarted core takes the first run's reference
  // density, so the latest cached state before t (0.05) continues the run bit for bit.
  auto s = hydrostaticSource(0.05);
  s->SetSchemePreset(vtkISPH2Source::PRESET_CONVENTIONAL);
  auto st = stepOn(s);
  outputAt(st.Get(), 0.05);
  outputAt(st.Get(), 0.1);
  auto mid = outputAt(st.Get(), 0.075);
  CHECK(st->GetNumberOfStepsTaken() == 100 + 25);
  auto s2 = hydrostaticSource(0.05);
  s2->SetSchemePreset(vtkISPH2Source::PRESET_CONVENTIONAL);
  auto straight = stepOn(s2);
  requireIdentical(mid, outputAt(straight.Get(), 0.075));
}

TEST_CASE("step: the cache holds at most MaxCachedStates, least recently used out",
          "[vtk][step]") {
  auto s = hydrostaticSource(0.05);
  auto st = stepOn(s);
  st->SetMaxCachedStates(2);
  for (double t : {0.01, 0.02, 0.03})
    outputAt(st.Get(), t);
  CHECK(st->GetNumberOfCachedStates() == 2);
  outputAt(st.Get(), 0.02); // cached: 0.02 and 0.03
  CHECK(st->GetNumberOfCacheHits() == 1);
  outputAt(st.Get(), 0.01); // evicted: restart
  CHECK(st->GetNumberOfCacheHits() == 1);
  CHECK(st->GetNumberOfRestarts() == 2);
  st->SetMaxCachedStates(1);
  outputAt(st.Get(), 0.01);
  CHECK(st->GetNumberOfCachedStates() == 1);
}

TEST_CASE("step: Noise Damping and its form reach the run's case, -1 keeps the case's",
          "[vtk][step]") {
  vtkNew<vtkISPH2Step> defaults;
  CHECK(defaults->GetNoiseDamping() == -1.0);
  defaults->SetNoiseDamping(-5.0);
  CHECK(defaults->GetNoiseDamping() == -1.0); // clamped: -1 is "the case's"
  // The Taylor-Green vortex on 10 x 10 particles: its sine field is not linear over a kernel
  // support, so a strong damping takes kinetic energy out of it. lambda 1000 is far above
  // the damping's explicit limit at the case's dt (2 / (lambda mu) = 2e-4 s on the lattice,
  // mu = 9, against 2e-3 s): it substeps instead of rejecting the run.
  auto s = vtkSmartPointer<vtkISPH2Source>::New();
  s->SetCaseFile(ISPH2_TEST_CASES_DIR "/taylor_green.toml");
  s->SetParticleSpacing(0.1);
  auto st = stepOn(s);
  auto catcher = vtkSmartPointer<ErrorCatcher>::New();
  st->AddObserver(vtkCommand::ErrorEvent, catcher);
  const auto kinetic = [](vtkPolyData* pd) {
    vtkDataArray* v = pd->GetPointData()->GetArray("velocity");
    REQUIRE(v != nullptr);
    double sum = 0.0;
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
      sum += v->GetComponent(i, 0) * v->GetComponent(i, 0) +
             v->GetComponent(i, 1) * v->GetComponent(i, 1);
    return sum;
  };
  st->SetNoiseDamping(0.0);
  const double undamped = kinetic(outputAt(st.Get(), 0.02));
  st->SetNoiseDamping(1000.0);
  st->SetNoiseDampingForm(0); // viscous (the case's default form is the biharmonic one)
  auto out = outputAt(st.Get(), 0.02);
  const double damped = kinetic(out);
  INFO("sum |v|^2 after 10 steps: lambda 0 " << undamped << ", viscous lambda 1000 " << damped);
  CHECK(catcher->count == 0);
  CHECK(isph2test::fieldValue(out, "step") == 10);
  CHECK(damped < (1.0 - 1e-3) * undamped);
  // The biharmonic form (Noise Damping Form) reaches the run too: another damping of the same
  // field, substepped as well (its limit 2 / (lambda mu^2) = 2.5e-5 s).
  st->SetNoiseDampingForm(1);
  const double biharmonic = kinetic(outputAt(st.Get(), 0.02));
  INFO("biharmonic, lambda 1000: " << biharmonic);
  CHECK(catcher->count == 0);
  CHECK(biharmonic < (1.0 - 1e-3) * undamped);
  CHECK(std::abs(biharmonic - damped) > 1e-3 * undamped);
}
