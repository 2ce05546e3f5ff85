#include "vtkRawVolumeReader.h"

#include "RawVolume.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkRawVolumeReader);

struct vtkRawVolumeReader::Internals
{
  pdvr::RawVolumeLayout Layout;
};

namespace
{
int VtkType(pdvr::RawScalar t)
{
  switch (t)
  {
    case pdvr::RawScalar::UInt8:
      return VTK_UNSIGNED_CHAR;
    case pdvr::RawScalar::Int8:
      return VTK_SIGNED_CHAR;
    case pdvr::RawScalar::UInt16:
      return VTK_UNSIGNED_SHORT;
    case pdvr::RawScalar::Int16:
      return VTK_SHORT;
    case pdvr::RawScalar::UInt32:
      return VTK_UNSIGNED_INT;
    case pdvr::RawScalar::Int32:
      return VTK_INT;
    case pdvr::RawScalar::Float32:
      return VTK_FLOAT;
    case pdvr::RawScalar::Float64:
      return VTK_DOUBLE;
  }
  return VTK_VOID;
}

bool EndsWithNoCase(const std::string& s, const char* tail)
{
  const size_t n = std::strlen(tail);
  return s.size() >= n && strncasecmp(s.c_str() + s.size() - n, tail, n) == 0;
}

// The array's name: the file's name without folder and extension.
std::string Stem(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  for (const char* ext : { ".gz", ".raw", ".dat" })
  {
    if (EndsWithNoCase(name, ext))
    {
      name.resize(name.size() - std::strlen(ext));
    }
  }
  return name.empty() ? std::string("scalars") : name;
}

// Voxel (i, j, k) of the whole volume to the update extent's arrays, one per component.
void CopyExtent(const unsigned char* whole, const long long dims[3], int components, int bytes, const int ext[6],
  const std::vector<vtkDataArray*>& arrays)
{
  vtkIdType out = 0;
  for (int k = ext[4]; k <= ext[5]; ++k)
  {
    for (int j = ext[2]; j <= ext[3]; ++j)
    {
      for (int i = ext[0]; i <= ext[1]; ++i, ++out)
      {
        const unsigned char* voxel = whole + ((k * dims[1] + j) * dims[0] + i) * components * bytes;
        for (int c = 0; c < components; ++c)
        {
          std::memcpy(static_cast<unsigned char*>(arrays[c]->GetVoidPointer(0)) + out * bytes, voxel + c * bytes,
            bytes);
        }
      }
    }
  }
}
}

vtkRawVolumeReader::vtkRawVolumeReader()
  : Layout(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkRawVolumeReader::~vtkRawVolumeReader() = default;

int vtkRawVolumeReader::CanReadFile(const char* fileName)
{
  // A descriptor is claimed when it parses, even if its payload is missing,
  // so that RequestInformation names the missing file (not Tecplot's reader).
  if (!fileName)
  {
    return 0;
  }
  const std::string path(fileName);
  pdvr::RawVolumeLayout layout;
  if (EndsWithNoCase(path, ".dat"))
  {
    std::string text(4096, '\0');
    FILE* f = std::fopen(fileName, "rb");
    if (!f)
    {
      return 0;
    }
    text.resize(std::fread(&text[0], 1, text.size(), f));
    std::fclose(f);
    return pdvr::ParseVolumeDescriptor(text, std::string(), &layout).empty() ? 1 : 0;
  }
  return pdvr::ParseRawFileName(path, &layout).empty() ? 1 : 0;
}

int vtkRawVolumeReader::Fail(const std::string& why)
{
  this->LastError = why;
  vtkErrorMacro(<< why);
  return 0;
}

int vtkRawVolumeReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  if (this->FileName.empty())
  {
    return this->Fail("no file name was given");
  }
  const double limit = this->MemoryLimitMiB > 0 ? this->MemoryLimitMiB * 1024.0 * 1024.0 : 0.0;
  pdvr::RawVolumeLayout& layout = this->Layout->Layout;
  const std::string err = pdvr::DescribeRawVolume(this->FileName, static_cast<std::uint64_t>(limit), &layout);
  if (!err.empty())
  {
    return this->Fail(err);
  }
  if (layout.Dims[0] > VTK_INT_MAX || layout.Dims[1] > VTK_INT_MAX || layout.Dims[2] > VTK_INT_MAX)
  {
    return this->Fail(this->FileName + ": a size exceeds VTK's extent range");
  }
  double spacing[3];
  for (int k = 0; k < 3; ++k)
  {
    spacing[k] = this->DataSpacing[k] > 0 ? this->DataSpacing[k] : layout.Spacing[k];
  }
  const int whole[6] = { 0, static_cast<int>(layout.Dims[0] - 1), 0, static_cast<int>(layout.Dims[1] - 1), 0,
    static_cast<int>(layout.Dims[2] - 1) };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), layout.Origin, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VtkType(layout.Type), 1);
  return 1;
}

int vtkRawVolumeReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!this->LastError.empty())
  {
    // The executive asks for data even after RequestInformation failed; the
    // error is already reported, and the output stays empty.
    output->Initialize();
    return 1;
  }
  const pdvr::RawVolumeLayout& layout = this->Layout->Layout;
  int ext[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  output->SetExtent(ext);
  const vtkIdType voxels = output->GetNumberOfPoints();
  const bool whole = voxels == layout.Dims[0] * layout.Dims[1] * layout.Dims[2];
  const int bytes = pdvr::RawScalarBytes(layout.Type);
  const std::string name = Stem(this->FileName);
  std::vector<vtkDataArray*> arrays;
  for (int c = 0; c < layout.Components; ++c)
  {
    vtkDataArray* a = vtkDataArray::CreateDataArray(VtkType(layout.Type));
    a->SetNumberOfTuples(voxels);
    a->SetName(layout.Components == 1 ? name.c_str() : (name + " " + std::to_string(c)).c_str());
    arrays.push_back(a);
  }
  std::string err;
  const std::uint64_t wholeBytes =
    static_cast<std::uint64_t>(layout.Dims[0] * layout.Dims[1] * layout.Dims[2]) * layout.Components * bytes;
  if (whole && layout.Components == 1)
  {
    err = pdvr::ReadRawVolume(layout, arrays[0]->GetVoidPointer(0), wholeBytes);
  }
  else
  {
    // Interleaved components or a piece of the volume: read it all, then copy out.
    std::vector<unsigned char> payload(wholeBytes);
    err = pdvr::ReadRawVolume(layout, payload.data(), wholeBytes);
    if (err.empty())
    {
      CopyExtent(payload.data(), layout.Dims, layout.Components, bytes, ext, arrays);
    }
  }
  for (vtkDataArray* a : arrays)
  {
    if (err.empty())
    {
      output->GetPointData()->AddArray(a);
    }
    a->Delete();
  }
  if (!err.empty())
  {
    output->Initialize();
    return this->Fail(err);
  }
  output->GetPointData()->SetActiveScalars(arrays.empty() ? nullptr : output->GetPointData()->GetArrayName(0));
  return 1;
}

void vtkRawVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "DataSpacing: " << this->DataSpacing[0] << " " << this->DataSpacing[1] << " "
     << this->DataSpacing[2] << "\n";
  os << indent << "MemoryLimitMiB: " << this->MemoryLimitMiB << "\n";
}
