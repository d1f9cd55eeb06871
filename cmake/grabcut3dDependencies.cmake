# The dependencies of every grabcut3d library, shared by the build and the installed package
# config (which includes this file through find_dependency-style calls).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # the normal filter's second thread
if(GRABCUT3D_ALGORITHM_ONLY)
  return()  # the algorithm module alone: Eigen and threads are all it needs
endif()
find_package(Boost 1.74 REQUIRED)
# search, kdtree, features, surface: the cloud module (neighbour graphs, normals, organized meshing).
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree features surface)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  IOPLY IOGeometry IOLegacy IOXML)
find_package(nlohmann_json 3.10 REQUIRED)
