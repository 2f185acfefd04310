<ServerManagerConfiguration>
  <!-- Defaults here must equal the C++ defaults (which come from the core's settings
       structs); tests/python/test_xml_defaults.py checks every one of them. -->
  <ProxyGroup name="filters">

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
