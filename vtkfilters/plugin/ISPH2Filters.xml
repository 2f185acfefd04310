<ServerManagerConfiguration>
  <!-- Defaults here must equal the C++ defaults (which come from the core's settings
       structs); tests/python/test_xml_defaults.py checks every one of them. -->
  <ProxyGroup name="sources">
    <SourceProxy name="ISPH2Source" class="vtkISPH2Source" label="ISPH2 Source">
      <Documentation short_help="The initial particles of an isph2 case."
                     long_help="A case file (the TOML isph2 run reads) or a built-in scene, as a particle state.">
        Builds the initial particles of a case: a case file, or a built-in scene name
        (hydrostatic, rotating_square, dam_break, taylor_green, ...). SchemePreset,
        ParticleSpacing and Settings change the case as isph2 run --scheme and --set do.
        The output follows the isph2 data contract (vertices; point arrays velocity,
        pressure, density, volume, mass, kind, free_surface, det_L, lambda_min,
        surface_normal; field data time, step, dt) and carries the effective case in the
        field data case_toml, which ISPH2Step runs.
      </Documentation>
      <StringVectorProperty name="CaseFile" label="Case File" command="SetCaseFile"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="toml" file_description="isph2 case files"/>
        </Hints>
        <Documentation>Case file path, or a built-in scene name such as hydrostatic or rotating_square.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="SchemePreset" label="Scheme Preset" command="SetSchemePreset"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="case"/>
          <Entry value="1" text="isph2"/>
          <Entry value="2" text="conventional"/>
        </EnumerationDomain>
        <Documentation>Scheme preset, as isph2 run --scheme: case keeps the case file's [scheme] preset.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ParticleSpacing" label="Particle Spacing" command="SetParticleSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing dx [m], as --set resolution.dx; 0 keeps the case's.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="Settings" label="Settings" command="AddSetting"
                            clean_command="ClearSettings" repeat_command="1"
                            number_of_elements_per_command="1" panel_visibility="advanced">
        <Documentation>More case changes, each section.key=value as the command line's --set.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfParticles" command="GetNumberOfParticles" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Particles of the last execution (all kinds).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfFluidParticles" command="GetNumberOfFluidParticles" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Fluid particles of the last execution.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Case">
        <Property name="CaseFile"/>
        <Property name="SchemePreset"/>
        <Property name="ParticleSpacing"/>
        <Property name="Settings"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ISPH2"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="ISPH2Step" class="vtkISPH2Step" label="ISPH2 Step">
      <Documentation short_help="Advances an isph2 state to the animation time."
                     long_help="Time-aware I-SPH(2) solver step: the animation time drives the simulation.">
        Advances the input state (an ISPH2Source, or any state of the data contract) to the
        requested time with the case's dt, as isph2 run does, and announces the output
        times (OutputInterval up to EndTime; 0 takes the case's). It continues from its
        live simulation, serves frames computed before from a bounded cache, and restarts
        when time goes back to an uncached frame or a parameter or the input changes. The
        case is CaseFile when set, else the input's (ISPH2Source). A numerical failure is
        an error with the solver's message, and the output is the last good state.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A state: velocity, pressure, density, volume, mass and kind point arrays.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The announced output times.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CaseFile" label="Case File" command="SetCaseFile"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="toml" file_description="isph2 case files"/>
        </Hints>
        <Documentation>Case file path or built-in scene name; empty: the input's case (from ISPH2Source).</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="Settings" label="Settings" command="AddSetting"
                            clean_command="ClearSettings" repeat_command="1"
                            number_of_elements_per_command="1" panel_visibility="advanced">
        <Documentation>Case changes, each section.key=value as --set.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="SchemePreset" label="Scheme Preset" command="SetSchemePreset"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="case"/>
          <Entry value="1" text="isph2"/>
          <Entry value="2" text="conventional"/>
        </EnumerationDomain>
        <Documentation>Scheme preset, as isph2 run --scheme: case keeps the case file's [scheme] preset.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PpeLaplacian" label="PPE Laplacian" command="SetPpeLaplacian"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="sph2"/>
          <Entry value="1" text="morris"/>
          <Entry value="2" text="composite"/>
          <Entry value="3" text="exact"/>
        </EnumerationDomain>
        <Documentation>Laplacian of the pressure Poisson equation (scheme.ppe_laplacian); case keeps the case's choice. composite: the least-squares projection of docs/projection_stability.md (use the cholmod solver); exact: the step's own divergence of its gradient (use umfpack; measured unstable in the time loop, kept for comparison).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Divergence" label="Divergence" command="SetDivergence"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="standard"/>
          <Entry value="1" text="corrected"/>
          <Entry value="2" text="near_surface"/>
          <Entry value="3" text="adjoint"/>
          <Entry value="4" text="adjoint_difference"/>
          <Entry value="5" text="adjoint_consistent"/>
          <Entry value="6" text="adjoint_interior"/>
          <Entry value="7" text="compatible"/>
        </EnumerationDomain>
        <Documentation>Divergence of v* in the PPE source (scheme.divergence); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="PressureGradient" label="Pressure Gradient" command="SetPressureGradient"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="difference"/>
          <Entry value="1" text="symmetric"/>
        </EnumerationDomain>
        <Documentation>Pressure gradient form (scheme.pressure_gradient); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GradientKernel" label="Gradient Kernel" command="SetGradientKernel"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="standard"/>
          <Entry value="1" text="corrected"/>
          <Entry value="2" text="sph2"/>
          <Entry value="3" text="compatible"/>
          <Entry value="4" text="sbp"/>
        </EnumerationDomain>
        <Documentation>Kernel gradient of the difference form (scheme.gradient_kernel); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ViscousLaplacian" label="Viscous Laplacian" command="SetViscousLaplacian"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="sph2"/>
          <Entry value="1" text="morris"/>
        </EnumerationDomain>
        <Documentation>Laplacian of the viscous term (scheme.viscous_laplacian); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SurfaceMethod" label="Surface Method" command="SetSurfaceMethod"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="marrone"/>
          <Entry value="1" text="marrone+det"/>
          <Entry value="2" text="det"/>
          <Entry value="3" text="none"/>
        </EnumerationDomain>
        <Documentation>Free-surface detector (scheme.surface.method); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LinearSolver" label="Linear Solver" command="SetLinearSolver"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="bicgstab_ilut"/>
          <Entry value="1" text="bicgstab_diagonal"/>
          <Entry value="2" text="umfpack"/>
          <Entry value="3" text="bicgstab_ilu0"/>
          <Entry value="4" text="cholmod"/>
          <Entry value="5" text="gmres_amg"/>
          <Entry value="6" text="bicgstab_amg"/>
        </EnumerationDomain>
        <Documentation>PPE solver (solver.type); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Shifting" label="Shifting" command="SetShifting"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="off"/>
          <Entry value="1" text="on"/>
        </EnumerationDomain>
        <Documentation>Particle shifting (scheme.shifting.enabled); case keeps the case's choice.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Projection" label="Projection" command="SetProjection"
                         number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="single"/>
          <Entry value="1" text="quadratic"/>
          <Entry value="2" text="quartic"/>
        </EnumerationDomain>
        <Documentation>How the projection is applied (scheme.projection); case keeps the case's choice. quadratic: (2P - P^2), a second solve per step, so that disordered particles' projection modes decay instead of growing; quartic: I - (I - P)^4, three further solves, which also keeps the nearly imaginary modes that quadratic lets grow by 1e-6 per step from growing (docs/projection_stability.md).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="NoiseDamping" label="Noise Damping" command="SetNoiseDamping"
                            number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1"/>
        <Documentation>The noise damping [1/s] (scheme.noise_damping): a dissipative stabilisation acting only on the velocity's deviation from its local linear field; the I-SPH(2) default is 4 with the biharmonic form (0 off, the paper's scheme; -1 keeps the case's; docs/projection_stability.md).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NoiseDampingForm" label="Noise Damping Form"
                         command="SetNoiseDampingForm" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="case"/>
          <Entry value="0" text="viscous"/>
          <Entry value="1" text="biharmonic"/>
        </EnumerationDomain>
        <Documentation>The noise damping's operator (scheme.noise_damping_form; the default is biharmonic); case keeps the case's choice. viscous: a viscosity noise_damping h^2 on that deviation; biharmonic: its operator applied twice, -noise_damping N N (N dimensionless), which damps particle-scale noise as strongly but a resolved flow's small deviation from linear by its square (docs/projection_stability.md).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="OutputInterval" label="Output Interval" command="SetOutputInterval"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Simulated seconds between announced times [s]; 0: the case's [output] interval.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="EndTime" label="End Time" command="SetEndTime"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Last announced time [s]; 0: the case's [time] end.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxCachedStates" label="Max Cached States"
                         command="SetMaxCachedStates" number_of_elements="1"
                         default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>States kept for going back in time (about 98 bytes per particle each); 0: none.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfStepsTaken" command="GetNumberOfStepsTaken" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Solver steps taken since the filter was made.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfRestarts" command="GetNumberOfRestarts" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Simulations (re)started since the filter was made.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfCacheHits" command="GetNumberOfCacheHits" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>Requests served from the state cache.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Case">
        <Property name="CaseFile"/>
        <Property name="Settings"/>
        <Property name="SchemePreset"/>
      </PropertyGroup>
      <PropertyGroup label="Scheme parts">
        <Property name="PpeLaplacian"/>
        <Property name="Divergence"/>
        <Property name="PressureGradient"/>
        <Property name="GradientKernel"/>
        <Property name="ViscousLaplacian"/>
        <Property name="SurfaceMethod"/>
        <Property name="LinearSolver"/>
        <Property name="Shifting"/>
        <Property name="Projection"/>
        <Property name="NoiseDamping"/>
        <Property name="NoiseDampingForm"/>
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="OutputInterval"/>
        <Property name="EndTime"/>
        <Property name="MaxCachedStates"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ISPH2"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ISPH2PressureVisualiser" class="vtkISPH2PressureVisualiser"
                 label="ISPH2 Pressure Visualiser">
      <Documentation short_help="Particle pressure on an image, masked outside the fluid, with isobars."
                     long_help="vtkSPHInterpolator with a 2D kernel and m/rho volumes; Shepard mask; normalised pressure.">
        Interpolates the fluid particles' pressure onto an image with VTK's
        vtkSPHInterpolator (2D quintic or cubic kernel, volumes mass/density,
        Shepard-normalised) and masks the points whose Shepard sum is below
        ShepardThreshold (fluid_mask = 0, pressure NaN). With gravity in the input's field
        data it adds pressure_normalised = p/(rho g H) and hydrostatic_deviation. The
        second output holds isobars of the masked pressure.
      </Documentation>
      <OutputPort name="Image" index="0"/>
      <OutputPort name="Isobars" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A state with pressure, mass and density point arrays (kind: fluid only).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="2"
                         default_values="200 200">
        <IntRangeDomain name="range" min="2 2"/>
        <Documentation>Image points in x and y.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="4"
                            default_values="0 0 0 0">
        <Documentation>Image box xmin xmax ymin ymax [m]; all 0: the particles' box grown by one smoothing length.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Kernel" label="Kernel" command="SetKernel"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="quintic"/>
          <Entry value="1" text="cubic"/>
        </EnumerationDomain>
        <Documentation>vtkSPHQuinticKernel (support 3h) or vtkSPHCubicKernel (2h), both in 2D.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SmoothingLength" label="Smoothing Length" command="SetSmoothingLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Kernel smoothing length h [m]; 0: the input's field data smoothing_length.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="ShepardThreshold" label="Shepard Threshold" command="SetShepardThreshold"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Shepard sum below which an image point is not fluid.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FluidOnly" label="Fluid Only" command="SetFluidOnly"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Interpolate fluid particles only (kind 0), not the walls' extrapolated pressures.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIsobars" label="Number Of Isobars"
                         command="SetNumberOfIsobars" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Isobars on the second output, evenly spaced inside the pressure range.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Image">
        <Property name="Resolution"/>
        <Property name="Bounds"/>
      </PropertyGroup>
      <PropertyGroup label="Interpolation">
        <Property name="Kernel"/>
        <Property name="SmoothingLength"/>
        <Property name="ShepardThreshold"/>
        <Property name="FluidOnly"/>
      </PropertyGroup>
      <PropertyGroup label="Isobars">
        <Property name="NumberOfIsobars"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ISPH2"/>
      </Hints>
    </SourceProxy>


    <SourceProxy name="ISPH2FreeSurfaceDetector" class="vtkISPH2FreeSurfaceDetector"
                 label="ISPH2 Free Surface Detector">
      <Documentation short_help="Flags the free-surface particles of a 2D point cloud."
                     long_help="Marrone et al. (2010) eigenvalue and scan-region test, with the I-SPH(2) det L criterion.">
        Flags the free-surface particles of a 2D point cloud (x, y; z ignored) and adds the
        point arrays free_surface (0/1), det_L, lambda_min and surface_normal. Particle
        volumes are the point array 'volume' when present, else ParticleSpacing^2.
        Marrone et al. (2010), J. Comput. Phys. 229; det L criterion of I-SPH(2).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A vtkPolyData point cloud, optionally with a 'volume' point array.</Documentation>
      </InputProperty>

      <DoubleVectorProperty name="ParticleSpacing" label="Particle Spacing"
                            command="SetParticleSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing dx [m]. Must be positive unless the input has a
          'volume' array and SmoothingLength is set.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" label="Smoothing Length"
                            command="SetSmoothingLength" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing length h [m]; 0 means h = HOverDx * ParticleSpacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HOverDx" label="H Over Dx" command="SetHOverDx"
                            number_of_elements="1" default_values="1.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Ratio h/dx used when SmoothingLength is 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="wendland_c2"/>
          <Entry value="1" text="cubic_spline"/>
          <Entry value="2" text="quintic_spline"/>
        </EnumerationDomain>
        <Documentation>SPH kernel (2D normalised): Wendland C2, cubic B-spline or quintic spline.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="marrone"/>
          <Entry value="1" text="marrone+det"/>
          <Entry value="2" text="det"/>
        </EnumerationDomain>
        <Documentation>marrone: lambda thresholds and scan region; marrone+det: also
          det L &lt;= DetSurface (I-SPH(2)); det: det L alone.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LambdaSurface" label="Lambda Surface"
                            command="SetLambdaSurface" number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1.5"/>
        <Documentation>lambda_min &lt;= this: surface.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LambdaInterior" label="Lambda Interior"
                            command="SetLambdaInterior" number_of_elements="1"
                            default_values="0.75">
        <DoubleRangeDomain name="range" min="0" max="1.5"/>
        <Documentation>lambda_min above this: interior; between LambdaSurface and this the
          scan region decides. Must not be below LambdaSurface.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DetSurface" label="Det Surface" command="SetDetSurface"
                            number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="1.5"/>
        <Documentation>det L &lt;= this: surface (methods marrone+det and det).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ScanRadiusFactor" label="Scan Radius Factor"
                            command="SetScanRadiusFactor" number_of_elements="1"
                            default_values="0.3333333333333333">
        <DoubleRangeDomain name="range" min="0.000001" max="1"/>
        <Documentation>Scan radius as a fraction of the kernel support (Marrone's h for a
          support of 3h: 1/3).</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Particles">
        <Property name="ParticleSpacing"/>
        <Property name="SmoothingLength"/>
        <Property name="HOverDx"/>
        <Property name="Kernel"/>
      </PropertyGroup>
      <PropertyGroup label="Detection">
        <Property name="Method"/>
        <Property name="LambdaSurface"/>
        <Property name="LambdaInterior"/>
        <Property name="DetSurface"/>
        <Property name="ScanRadiusFactor"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ISPH2"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ISPH2Derivatives" class="vtkISPH2Derivatives"
                 label="ISPH2 Derivatives">
      <Documentation short_help="Gradient, Hessian and Laplacian of a point array."
                     long_help="Standard, corrected or SPH(2) operators on a 2D point cloud.">
        Adds point arrays NAME_gradient, NAME_hessian (xx, yy, xy) and NAME_laplacian for
        the chosen one-component point array NAME. The SPH(2) operators (I-SPH(2)) are
        exact for quadratic fields in a full kernel support.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="1"/>
        <Documentation>A vtkPolyData point cloud with a one-component point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray" label="Input Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to differentiate.</Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="ParticleSpacing" label="Particle Spacing"
                            command="SetParticleSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing dx [m]. Must be positive unless the input has a
          'volume' array and SmoothingLength is set.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" label="Smoothing Length"
                            command="SetSmoothingLength" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing length h [m]; 0 means h = HOverDx * ParticleSpacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HOverDx" label="H Over Dx" command="SetHOverDx"
                            number_of_elements="1" default_values="1.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Ratio h/dx used when SmoothingLength is 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="wendland_c2"/>
          <Entry value="1" text="cubic_spline"/>
          <Entry value="2" text="quintic_spline"/>
        </EnumerationDomain>
        <Documentation>SPH kernel (2D normalised): Wendland C2, cubic B-spline or quintic spline.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Operator" command="SetOperator" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="standard"/>
          <Entry value="1" text="corrected"/>
          <Entry value="2" text="sph2"/>
        </EnumerationDomain>
        <Documentation>standard: plain SPH sums (Morris Laplacian); corrected: L-corrected
          kernel gradient; sph2: the SPH(2) operators.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Field">
        <Property name="SelectInputArray"/>
        <Property name="Operator"/>
      </PropertyGroup>
      <PropertyGroup label="Particles">
        <Property name="ParticleSpacing"/>
        <Property name="SmoothingLength"/>
        <Property name="HOverDx"/>
        <Property name="Kernel"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="ISPH2"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
