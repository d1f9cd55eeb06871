#include "grabcut3d/cloud/grabcut3d_cloud.h"

#include "grabcut3d/cloud/impl/grabcut3d_cloud.hpp"

// The point types the library is built for (see the header for others).
template class grabcut3d::GrabCut3DCloud<pcl::PointXYZ>;
template class grabcut3d::GrabCut3DCloud<pcl::PointXYZRGB>;
template class grabcut3d::GrabCut3DCloud<pcl::PointXYZRGBA>;
template class grabcut3d::GrabCut3DCloud<pcl::PointNormal>;
