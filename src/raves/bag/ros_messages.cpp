#include "raves/bag/ros_messages.hpp"

namespace raves::bag_detail {

PointCloud2Msg readPointCloud2(WireReader& in) {
  PointCloud2Msg m;
  m.stamp_ns = in.header(&m.frame_id);
  m.height = in.u32();
  m.width = in.u32();
  const std::uint32_t n = in.sequenceLength(13);  // name length, offset, datatype, count
  m.fields.resize(n);
  for (auto& f : m.fields) {
    f.name = in.string();
    f.offset = in.u32();
    f.datatype = in.u8();
    f.count = in.u32();
  }
  m.is_bigendian = in.boolean();
  m.point_step = in.u32();
  m.row_step = in.u32();
  m.data = in.bytes(in.sequenceLength(1));
  m.is_dense = in.boolean();
  return m;
}

ImageMsg readImage(WireReader& in) {
  ImageMsg m;
  m.stamp_ns = in.header(&m.frame_id);
  m.height = in.u32();
  m.width = in.u32();
  m.encoding = in.string();
  m.is_bigendian = in.u8() != 0;
  m.step = in.u32();
  m.data = in.bytes(in.sequenceLength(1));
  return m;
}

CompressedImageMsg readCompressedImage(WireReader& in) {
  CompressedImageMsg m;
  m.stamp_ns = in.header(&m.frame_id);
  m.format = in.string();
  m.data = in.bytes(in.sequenceLength(1));
  return m;
}

CameraInfoMsg readCameraInfo(WireReader& in) {
  CameraInfoMsg m;
  m.stamp_ns = in.header(&m.frame_id);
  m.height = in.u32();
  m.width = in.u32();
  m.distortion_model = in.string();
  m.D.resize(in.sequenceLength(8));
  for (double& d : m.D) d = in.f64();
  for (double& k : m.K) k = in.f64();
  for (double& r : m.R) r = in.f64();
  for (double& p : m.P) p = in.f64();
  m.binning_x = in.u32();
  m.binning_y = in.u32();
  return m;  // the region of interest that follows is not needed
}

LivoxCustomMsg readLivoxCustom(WireReader& in) {
  LivoxCustomMsg m;
  m.stamp_ns = in.header(&m.frame_id);
  m.timebase = in.u64();
  in.u32();  // point_num, which repeats the length of points
  m.lidar_id = in.u8();
  in.bytes(3);  // reserved
  m.points.resize(in.sequenceLength(19));
  for (auto& p : m.points) {
    p.offset_time = in.u32();
    p.x = in.f32();
    p.y = in.f32();
    p.z = in.f32();
    p.reflectivity = in.u8();
    p.tag = in.u8();
    p.line = in.u8();
  }
  return m;
}

}  // namespace raves::bag_detail
