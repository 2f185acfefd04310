/**
 * @class vtkISPH2OSMesaFactory
 * @brief Object factory that makes vtkRenderWindow::New() return a
 * vtkISPH2OSMesaRenderWindow, so that unchanged VTK and ParaView code renders through
 * OSMesa with no X server.
 *
 * Overrides vtkRenderWindow and vtkOpenGLRenderWindow with vtkISPH2OSMesaRenderWindow, and
 * vtkRenderWindowInteractor with vtkGenericRenderWindowInteractor (the X interactor would
 * open a display and crash in XSync without one). The X classes' entries in VTK's own
 * factories are disabled, since VTK asks the factories in the order they registered.
 *
 * Install() runs when the ISPH2Rendering library is loaded (which is how the launchers use
 * it: LD_PRELOAD into pvbatch/pvpython, with `--no-mpi --disable-xdisplay-test`), unless
 * the environment variable ISPH2_OSMESA_FACTORY is "0". C++ code that links the library
 * can also call Install()/Uninstall() itself.
 */
#ifndef vtkISPH2OSMesaFactory_h
#define vtkISPH2OSMesaFactory_h

#include "ISPH2RenderingModule.h" // for the export macro
#include "vtkObjectFactory.h"

class ISPH2RENDERING_EXPORT vtkISPH2OSMesaFactory : public vtkObjectFactory
{
public:
  static vtkISPH2OSMesaFactory* New();
  vtkTypeMacro(vtkISPH2OSMesaFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /**
   * Registers the factory (once) and disables the X render window and interactor
   * overrides of the factories registered before it. Returns true if it is installed.
   */
  static bool Install();

  /**
   * Unregisters the factory and re-enables the X overrides.
   */
  static void Uninstall();

  /**
   * Whether the factory is registered.
   */
  static bool IsInstalled();

protected:
  vtkISPH2OSMesaFactory();
  ~vtkISPH2OSMesaFactory() override = default;

private:
  vtkISPH2OSMesaFactory(const vtkISPH2OSMesaFactory&) = delete;
  void operator=(const vtkISPH2OSMesaFactory&) = delete;
};

#endif
