#include "vtkISPH2OSMesaFactory.h"

#include "vtkAutoInit.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkISPH2OSMesaRenderWindow.h"
#include "vtkVersionMacros.h"

#include <cstdlib>
#include <cstring>

// Register VTK's OpenGL2 and UI factories now, before ours, so that their X overrides
// exist when Install() disables them; otherwise a later autoinit (for instance when
// pvpython imports vtkRenderingOpenGL2) would register them enabled, ahead of nothing we
// could still switch off. Static objects of one file initialise in order of definition.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingUI);

vtkStandardNewMacro(vtkISPH2OSMesaFactory);

VTK_CREATE_CREATE_FUNCTION(vtkISPH2OSMesaRenderWindow);
VTK_CREATE_CREATE_FUNCTION(vtkGenericRenderWindowInteractor);

namespace
{
// The overrides VTK's own factories register for X, which must not win over ours.
struct isph2XOverride
{
  const char* Class;
  const char* Subclass;
};
const isph2XOverride isph2XOverrides[] = {
  { "vtkRenderWindow", "vtkXOpenGLRenderWindow" },
  { "vtkOpenGLRenderWindow", "vtkXOpenGLRenderWindow" },
  { "vtkRenderWindowInteractor", "vtkXRenderWindowInteractor" },
};

vtkISPH2OSMesaFactory* isph2Installed = nullptr;

// Installs the factory when the library is loaded (LD_PRELOAD or an ordinary link).
struct isph2InstallAtLoad
{
  isph2InstallAtLoad()
  {
    const char* flag = std::getenv("ISPH2_OSMESA_FACTORY");
    if (!flag || std::strcmp(flag, "0") != 0)
    {
      vtkISPH2OSMesaFactory::Install();
    }
  }
} isph2InstallAtLoadInstance;
} // namespace

//------------------------------------------------------------------------------
vtkISPH2OSMesaFactory::vtkISPH2OSMesaFactory()
{
  this->RegisterOverride("vtkRenderWindow", "vtkISPH2OSMesaRenderWindow",
    "OSMesa render window (isph2)", 1, vtkObjectFactoryCreatevtkISPH2OSMesaRenderWindow);
  this->RegisterOverride("vtkOpenGLRenderWindow", "vtkISPH2OSMesaRenderWindow",
    "OSMesa render window (isph2)", 1, vtkObjectFactoryCreatevtkISPH2OSMesaRenderWindow);
  this->RegisterOverride("vtkRenderWindowInteractor", "vtkGenericRenderWindowInteractor",
    "interactor without a display (isph2)", 1,
    vtkObjectFactoryCreatevtkGenericRenderWindowInteractor);
}

//------------------------------------------------------------------------------
const char* vtkISPH2OSMesaFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

//------------------------------------------------------------------------------
const char* vtkISPH2OSMesaFactory::GetDescription()
{
  return "isph2: OSMesa render window for rendering without an X server";
}

//------------------------------------------------------------------------------
bool vtkISPH2OSMesaFactory::Install()
{
  if (!isph2Installed)
  {
    isph2Installed = vtkISPH2OSMesaFactory::New();
    vtkObjectFactory::RegisterFactory(isph2Installed);
  }
  for (const auto& entry : isph2XOverrides)
  {
    vtkObjectFactory::SetAllEnableFlags(0, entry.Class, entry.Subclass);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaFactory::Uninstall()
{
  if (!isph2Installed)
  {
    return;
  }
  vtkObjectFactory::UnRegisterFactory(isph2Installed);
  isph2Installed->Delete();
  isph2Installed = nullptr;
  for (const auto& entry : isph2XOverrides)
  {
    vtkObjectFactory::SetAllEnableFlags(1, entry.Class, entry.Subclass);
  }
}

//------------------------------------------------------------------------------
bool vtkISPH2OSMesaFactory::IsInstalled()
{
  return isph2Installed != nullptr;
}

//------------------------------------------------------------------------------
void vtkISPH2OSMesaFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (isph2Installed == this ? "yes" : "no") << "\n";
}
