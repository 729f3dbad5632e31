<ServerManagerConfiguration>
  <!--
    The "Brick Vertex Volume" representation: ParaView's volume representation
    for image data (UniformGridVolumeRepresentation, class
    vtkImageVolumeRepresentation) with BrickVertex empty-space skipping. It
    inherits every property of ParaView's "Volume", shares their values with it
    (ShareProperties below) and adds BrickSize, EmptySpaceSkipping,
    SkippingTolerance and the
    skipping statistics.
  -->
  <ProxyGroup name="representations">
    <!-- BrickVertexRepresentationProxy: vtkSMBrickVertexRepresentationProxy,
         a vtkSMRepresentationProxy whose statistics (information
         properties) are gathered from every server rank. -->
    <BrickVertexRepresentationProxy name="BrickVertexVolumeRepresentation"
                                    class="vtkBrickVertexVolumeRepresentation"
                                    processes="client|renderserver|dataserver"
                                    base_proxygroup="representations"
                                    base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        ParaView's Volume representation for image data, rendered with
        BrickVertex empty-space skipping (Chae and Shin): bricks the opacity
        transfer function makes transparent are not ray cast. The image is
        the one ParaView's Volume renders.
      </Documentation>

      <IntVectorProperty name="BrickSize"
                         label="Brick Size"
                         command="SetBrickSize"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>
          Edge of a brick in cells; 0 chooses the size automatically (8).
          Smaller bricks skip more empty space, larger ones cost less to cull
          and rasterise. Values above 4096 are clamped.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EmptySpaceSkipping"
                         label="Empty Space Skipping"
                         command="SetEmptySpaceSkipping"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Skip the bricks the opacity function makes transparent. Off renders
          exactly like ParaView's Volume representation.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SkippingTolerance"
                            label="Skipping Tolerance"
                            command="SetSkippingTolerance"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          The largest error any pixel may get from skipping, per colour
          channel (2/255 = 0.00784: two grey levels). 0 (default) renders
          exactly ParaView's Volume image. Above one level it also skips
          bricks whose opacity is faint enough, within a per-ray budget that
          keeps every pixel within the tolerance. Composite blending of one
          component with a 1D scalar opacity only; other modes stay exact.
        </Documentation>
      </DoubleVectorProperty>

      <!-- The slice function is ParaView's Volume's (shared, see the
           Extension). Without this override the inherited proxy-list domain
           resets the shared value, leaving this representation without a
           slice function. -->
      <ProxyProperty command="SetSliceFunction"
                     label="Slice Type"
                     name="SliceFunction"
                     override="1">
        <ProxyGroupDomain name="groups">
          <Group name="implicit_functions" />
        </ProxyGroupDomain>
        <Documentation>The slice function (shared with ParaView's Volume representation).</Documentation>
      </ProxyProperty>

      <!-- Statistics of the last frame, over all ranks that hold a piece
           (vtkPVBrickVertexInformation); call UpdatePropertyInformation()
           before reading them. Labels spell the names, so that Python sees
           the same names (display.NumberOfVisibleBricks). -->
      <IntVectorProperty name="NumberOfBricks"
                         label="Number Of Bricks"
                         command="GetNumberOfBricks"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>Bricks of the volume (sum over the pieces).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfVisibleBricks"
                         label="Number Of Visible Bricks"
                         command="GetNumberOfVisibleBricks"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>Bricks that survived the last cull (sum over the pieces).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LastCullTime"
                            label="Last Cull Time"
                            command="GetLastCullTime"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>Duration of the last cull in milliseconds (the longest over the pieces).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CullCount"
                         label="Cull Count"
                         command="GetCullCount"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>How many times the cull ran (the most any piece ran).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BrickSizeInUse"
                         label="Brick Size In Use"
                         command="GetBrickSizeInUse"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>The brick edge in use (BrickSize, or the automatic choice for 0).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SkippingActive"
                         label="Skipping Active"
                         command="GetSkippingActive"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>1 when every piece rendered its last frame with empty-space skipping.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfPieces"
                         label="Number Of Pieces"
                         command="GetNumberOfPieces"
                         information_only="1"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Documentation>Ranks holding a piece of the volume.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="FallbackReason"
                            label="Fallback Reason"
                            command="GetFallbackReason"
                            information_only="1"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <SimpleStringInformationHelper />
        <Documentation>Why the last frame rendered without skipping (empty when it skipped).</Documentation>
      </StringVectorProperty>
      <IdTypeVectorProperty name="GPUMemorySize"
                            label="GPU Memory Size"
                            command="GetGPUMemorySize"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>Bytes of GPU buffers and textures the BrickVertex mappers hold beyond VTK's own (sum over the pieces).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="BrickGPUMemorySize"
                            label="Brick GPU Memory Size"
                            command="GetBrickGPUMemorySize"
                            information_only="1"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <SimpleIdTypeInformationHelper />
        <Documentation>The part of GPUMemorySize that grows with the number of bricks (sum over the pieces).</Documentation>
      </IdTypeVectorProperty>
      <!-- end of BrickVertexVolumeRepresentation -->
    </BrickVertexRepresentationProxy>

  <!-- Extensions live in the group of the proxy they extend. -->
  <Extension name="UniformGridRepresentation">
    <Documentation>
      Adds "Brick Vertex Volume" to the representation types of image data,
      beside ParaView's "Volume".
    </Documentation>
    <RepresentationType subproxy="BrickVertexVolumeRepresentation"
                        text="Brick Vertex Volume" />
    <SubProxy>
      <Proxy name="BrickVertexVolumeRepresentation"
             proxygroup="representations"
             proxyname="BrickVertexVolumeRepresentation" />
      <!-- Colour and opacity maps, shading, blend modes, cropping, slicing:
           the values of ParaView's Volume representation. -->
      <ShareProperties subproxy="VolumeRepresentation">
        <Exception name="Input" />
        <Exception name="Visibility" />
        <Exception name="Representation" />
      </ShareProperties>
      <ExposedProperties>
        <PropertyGroup label="Brick Vertex">
          <Property name="BrickSize" />
          <Property name="EmptySpaceSkipping" />
          <Property name="SkippingTolerance" />
          <Property name="NumberOfBricks" />
          <Property name="NumberOfVisibleBricks" />
          <Property name="LastCullTime" />
          <Property name="CullCount" />
          <Property name="BrickSizeInUse" />
          <Property name="SkippingActive" />
          <Property name="NumberOfPieces" />
          <Property name="FallbackReason" />
          <Property name="GPUMemorySize" />
          <Property name="BrickGPUMemorySize" />
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator"
                                     mode="visibility"
                                     property="Representation"
                                     value="Brick Vertex Volume" />
          </Hints>
        </PropertyGroup>
      </ExposedProperties>
    </SubProxy>

    <!-- ParaView 5.11 shows its "Volume Rendering" and "Cropping Parameters"
         groups only for the representation types "Volume" and "NVIDIA IndeX"
         (GenericDecorator on Representation). These groups list the same
         properties with the same labels and add "Brick Vertex Volume"; being
         declared later, they are the groups the properties panel uses, so the
         panel is unchanged for "Volume" and complete for "Brick Vertex
         Volume". -->
    <PropertyGroup label="Volume Rendering">
      <Property name="ScalarOpacityUnitDistance" />
      <Property name="ScalarOpacityFunction" />
      <Property name="TransferFunction2D" />
      <Property name="UseSeparateOpacityArray" />
      <Property name="OpacityArrayName" />
      <Property name="OpacityComponent" />
      <Property name="UseTransfer2D" />
      <Property name="UseGradientForTransfer2D" />
      <Property name="ColorArray2Name" />
      <Property name="ColorArray2Component" />
      <Property name="VolumeRenderingMode" />
      <Property name="Shade" />
      <Property name="GlobalIlluminationReach" />
      <Property name="VolumetricScatteringBlending" />
      <Property name="VolumeAnisotropy" />
      <Property name="InterpolationType" />
      <Property name="BlendMode" />
      <Property name="IsosurfaceValues" />
      <Property name="SliceFunction" />
      <Property name="UseCropping" />
      <Hints>
        <PropertyWidgetDecorator type="CompositeDecorator">
          <Expression type="or">
            <PropertyWidgetDecorator type="GenericDecorator"
                                     mode="visibility"
                                     property="Representation"
                                     value="Volume" />
            <PropertyWidgetDecorator type="GenericDecorator"
                                     mode="visibility"
                                     property="Representation"
                                     value="NVIDIA IndeX" />
            <PropertyWidgetDecorator type="GenericDecorator"
                                     mode="visibility"
                                     property="Representation"
                                     value="Brick Vertex Volume" />
          </Expression>
        </PropertyWidgetDecorator>
      </Hints>
    </PropertyGroup>
    <PropertyGroup label="Cropping Parameters" panel_widget="InteractiveBox">
      <Property function="Position" name="CroppingOrigin" />
      <Property function="Scale" name="CroppingScale" />
      <Property function="Input" name="DummyInput" />
      <Hints>
        <PropertyWidgetDecorator type="CompositeDecorator">
          <Expression type="and">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Volume" />
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="NVIDIA IndeX" />
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Brick Vertex Volume" />
            </Expression>
            <PropertyWidgetDecorator type="GenericDecorator"
                                     mode="visibility"
                                     property="UseCropping"
                                     value="1" />
          </Expression>
        </PropertyWidgetDecorator>
      </Hints>
    </PropertyGroup>
  </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
