// The OSMesa render window renders known scenes with no X server (ctest unsets DISPLAY):
// image size, not blank, the expected colours where the scene puts them.
#include <catch2/catch.hpp>

#include "vtkISPH2OSMesaFactory.h"
#include "vtkISPH2OSMesaRenderWindow.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <cstdlib>
#include <set>
#include <string>

namespace
{
using RGB = std::array<int, 3>;

// The window's current image, read back as VTK does for a screenshot.
vtkSmartPointer<vtkImageData> capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}

RGB pixel(vtkImageData* image, int i, int j)
{
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(i, j, 0));
  return { p[0], p[1], p[2] };
}

bool near(const RGB& a, const RGB& b, int tolerance)
{
  for (int c = 0; c < 3; ++c)
  {
    if (std::abs(a[c] - b[c]) > tolerance)
    {
      return false;
    }
  }
  return true;
}

// A red sphere filling the middle of a white background, flat lit (ambient only) so that
// its colour is exact.
void addSphere(vtkRenderer* renderer)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
}
} // namespace

TEST_CASE("OSMesa window renders a red sphere at the requested size", "[osmesa]")
{
  REQUIRE(std::getenv("DISPLAY") == nullptr); // the point of the test: no X server
  vtkNew<vtkISPH2OSMesaRenderWindow> window;
  REQUIRE(window->SupportsOpenGL() == 1);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  addSphere(renderer);
  window->SetSize(320, 240);
  window->Render();
  INFO("renderer: " << window->GetRendererString());
  CHECK(std::string(window->GetRendererString()).find("OpenGL") != std::string::npos);

  auto image = capture(window);
  int dims[3];
  image->GetDimensions(dims);
  CHECK(dims[0] == 320);
  CHECK(dims[1] == 240);
  CHECK(near(pixel(image, 160, 120), { 255, 0, 0 }, 2));  // centre: the sphere
  CHECK(near(pixel(image, 2, 2), { 255, 255, 255 }, 2));  // corners: background
  CHECK(near(pixel(image, 317, 237), { 255, 255, 255 }, 2));
}

TEST_CASE("OSMesa window follows size changes", "[osmesa]")
{
  vtkNew<vtkISPH2OSMesaRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  addSphere(renderer);
  for (const auto& size : { std::array<int, 2>{ 200, 100 }, std::array<int, 2>{ 640, 360 },
         std::array<int, 2>{ 101, 77 } })
  {
    window->SetSize(size[0], size[1]);
    renderer->ResetCamera();
    window->Render();
    auto image = capture(window);
    int dims[3];
    image->GetDimensions(dims);
    CHECK(dims[0] == size[0]);
    CHECK(dims[1] == size[1]);
    CHECK(near(pixel(image, size[0] / 2, size[1] / 2), { 255, 0, 0 }, 2));
  }
}

TEST_CASE("OSMesa window draws coloured points where the camera puts them", "[osmesa]")
{
  // Four big points in the corners of a 2D view: red (bottom left), green (bottom right),
  // blue (top right), black (top left), on a white background; like the particles of the
  // comparison animation, drawn as points.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("colour");
  const double xy[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  const unsigned char rgb[4][3] = { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 }, { 0, 0, 0 } };
  for (int k = 0; k < 4; ++k)
  {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(xy[k][0], xy[k][1], 0.0));
    colours->InsertNextTypedTuple(rgb[k]);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  cloud->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(20);
  actor->GetProperty()->SetLighting(false);

  vtkNew<vtkISPH2OSMesaRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(2.0); // half height 2: the points sit at +-1, a quarter in
  window->SetSize(400, 400);
  renderer->ResetCameraClippingRange();
  window->Render();

  auto image = capture(window);
  CHECK(near(pixel(image, 100, 100), { 255, 0, 0 }, 2));
  CHECK(near(pixel(image, 300, 100), { 0, 255, 0 }, 2));
  CHECK(near(pixel(image, 300, 300), { 0, 0, 255 }, 2));
  CHECK(near(pixel(image, 100, 300), { 0, 0, 0 }, 2));
  CHECK(near(pixel(image, 200, 200), { 255, 255, 255 }, 2));
  // Not blank: the five colours above and nothing else but edge blending.
  std::set<int> distinct;
  for (int j = 0; j < 400; j += 5)
  {
    for (int i = 0; i < 400; i += 5)
    {
      const RGB c = pixel(image, i, j);
      distinct.insert((c[0] << 16) | (c[1] << 8) | c[2]);
    }
  }
  CHECK(distinct.size() >= 5);
}

TEST_CASE("the factory makes vtkRenderWindow::New() an OSMesa window", "[osmesa][factory]")
{
  REQUIRE(vtkISPH2OSMesaFactory::IsInstalled()); // installed when the library loaded
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  CHECK(std::string(window->GetClassName()) == "vtkISPH2OSMesaRenderWindow");
  vtkSmartPointer<vtkRenderWindowInteractor> interactor =
    vtkSmartPointer<vtkRenderWindowInteractor>::New();
  CHECK(std::string(interactor->GetClassName()) == "vtkGenericRenderWindowInteractor");

  // The factory's window renders like a directly created one, interactor attached.
  interactor->SetRenderWindow(window);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  addSphere(renderer);
  window->SetSize(120, 90);
  window->Render();
  auto image = capture(window);
  CHECK(near(pixel(image, 60, 45), { 255, 0, 0 }, 2));

  vtkISPH2OSMesaFactory::Uninstall();
  CHECK_FALSE(vtkISPH2OSMesaFactory::IsInstalled());
  vtkISPH2OSMesaFactory::Install();
  CHECK(vtkISPH2OSMesaFactory::IsInstalled());
}
