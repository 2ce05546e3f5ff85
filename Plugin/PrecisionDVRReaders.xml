<ServerManagerConfiguration>
  <!-- Readers for the volumes of the CLI's data catalogue that ParaView 5.11
       cannot open (issue 14 item 6). Proxy names sort before "ImageReader"
       and "TecplotReader": where several readers claim an extension,
       OpenDataFile in Python takes the first by name that can read the file
       (the GUI lists them all), and both of those claim these files and
       read them wrong (one voxel; a Tecplot error). -->
  <ProxyGroup name="sources">
    <SourceProxy name="DVRRawVolumeReader" class="vtkRawVolumeReader" label="Raw Volume Reader (PrecisionDVR)">
      <Documentation short_help="Raw volume described by a .dat or by its file name.">
        Reads a raw volume whose layout a Voreen or Inviwo descriptor (.dat:
        ObjectFileName or RawFile, Resolution, Format, SliceThickness or
        BasisVector1..3, ByteOrder) or its own file name gives
        (name_WxHxD_type[le|be].raw, optionally .raw.gz; type uint8, int8,
        uint16, int16, uint32, int32, float32 or float64). The payload's size
        is checked before a voxel is read. Several components per voxel give
        one array per component.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .dat descriptor or the named .raw / .raw.gz file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DataSpacing" command="SetDataSpacing" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Voxel spacing; 0 takes the file's own (SliceThickness or the basis;
          1 when the file says none, as for a named .raw).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MemoryLimitMiB" command="SetMemoryLimitMiB" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The most the volume may take as doubles, in MiB (0: half the
          physical memory). A larger volume is refused before it is read.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="dat raw raw.gz"
                       file_description="Raw Volume (Voreen/Inviwo .dat, name_WxHxD_type.raw)"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="DVRSLCReader" class="vtkSLCVolumeReader" label="SLC Reader (PrecisionDVR)">
      <Documentation short_help="SLC volume (VTK's SLC reader behind a header check).">
        Reads an SLC volume (uncompressed or run-length encoded) with VTK's
        vtkSLCReader, after checking the header against the file: a size that
        overflows, exceeds half the memory, or promises more than the file
        holds is refused with the numbers.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .slc file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="slc" file_description="SLC Volume"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
