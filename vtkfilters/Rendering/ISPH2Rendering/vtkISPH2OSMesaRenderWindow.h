/**
 * @class vtkISPH2OSMesaRenderWindow
 * @brief A render window that draws through Mesa's OSMesa into memory: no X server, no
 * Xvfb, no DISPLAY.
 *
 * ParaView 5.11's VTK on Debian is built for X only and has no vtkOSOpenGLRenderWindow, so
 * this class supplies one: a vtkGenericOpenGLRenderWindow that owns an OSMesa context
 * (RGBA, 24-bit depth, 8-bit stencil, core profile 3.2, llvmpipe) and a colour buffer that
 * follows the window size. VTK renders into its own framebuffer objects as usual;
 * screenshots (vtkWindowToImageFilter, ParaView's SaveScreenshot) read those back.
 *
 * Use it directly from C++ (it needs the GLX shim of this module, linked in with it, and
 * libOSMesa ahead of libOpenGL on the link line; see ISPH2::Rendering's CMakeLists), or
 * let vtkISPH2OSMesaFactory hand it out for every vtkRenderWindow::New(), which is what
 * the launchers do for pvbatch/pvpython with LD_PRELOAD.
 *
 * @sa vtkISPH2OSMesaFactory
 */
#ifndef vtkISPH2OSMesaRenderWindow_h
#define vtkISPH2OSMesaRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "ISPH2RenderingModule.h" // for the export macro

#include <memory> // for the private implementation

class ISPH2RENDERING_EXPORT vtkISPH2OSMesaRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkISPH2OSMesaRenderWindow* New();
  vtkTypeMacro(vtkISPH2OSMesaRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Creates the OSMesa context (if there is none yet) and makes it current. Safe to call
   * more than once.
   */
  void Initialize() override;

  /**
   * Releases the graphics resources with the context current, then destroys the context.
   * The next render creates a new one.
   */
  void Finalize() override;

  /**
   * Binds the context to the colour buffer, resizing the buffer to the window size first.
   */
  void MakeCurrent() override;

  /**
   * Unbinds the context from the calling thread.
   */
  void ReleaseCurrent() override;

  /**
   * True when this window's OSMesa context is the current one.
   */
  bool IsCurrent() override;

  /**
   * 1 when an OSMesa context with OpenGL 3.2 or later could be created.
   */
  int SupportsOpenGL() override;

  /**
   * 0: OSMesa renders in memory, not through a display.
   */
  vtkTypeBool IsDirect() override;

  /**
   * A fixed, large "screen" (8192 x 8192 pixels): there is no screen, and ParaView only
   * uses this to limit the size of views and screenshots.
   */
  int* GetScreenSize() VTK_SIZEHINT(2) override;

  /**
   * Makes the context current before VTK's own initialisation: GLEW needs a current
   * context to read the GL version ("Missing GL version" otherwise).
   */
  void OpenGLInit() override;

  /**
   * The OpenGL renderer string of the current context (for example "llvmpipe (LLVM 15.0.6,
   * 256 bits)"), or an empty string before the first render.
   */
  const char* GetRendererString();

protected:
  vtkISPH2OSMesaRenderWindow();
  ~vtkISPH2OSMesaRenderWindow() override;

  /**
   * Creates the context if needed; false (and an error) when OSMesa refuses.
   */
  bool EnsureContext();

private:
  vtkISPH2OSMesaRenderWindow(const vtkISPH2OSMesaRenderWindow&) = delete;
  void operator=(const vtkISPH2OSMesaRenderWindow&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
