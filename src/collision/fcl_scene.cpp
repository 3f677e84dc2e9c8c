// FCL ground truth: obstacles as fcl::Box/Cylinder/Sphere in a DynamicAABBTree manager.
// Headers: the specific ones, not <fcl/fcl.h> (compile time; docs/reference.md §14.9). Distances
// use GST_INDEP (FCL 0.7.0's default GST_LIBCCD gets box-box distances wrong, §14.9 there);
// sphere-primitive pairs are closed form in both solvers.
#include "fcl_scene.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <limits>

namespace ompl_kino_ro::collision::detail {

struct FclScene::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Sphered> point = std::make_shared<fcl::Sphered>(0.0);
};

FclScene::FclScene(const std::vector<Obstacle>& obstacles) : impl_(std::make_unique<Impl>()) {
  impl_->objects.reserve(obstacles.size());
  std::vector<fcl::CollisionObjectd*> raw;
  raw.reserve(obstacles.size());
  for (const Obstacle& o : obstacles) {
    std::shared_ptr<fcl::CollisionGeometryd> geom;
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    switch (o.type) {
      case Obstacle::Type::kBox:
        geom = std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
        rot = Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        break;
      case Obstacle::Type::kCylinder:
        geom = std::make_shared<fcl::Cylinderd>(o.radius, o.height);
        break;
      case Obstacle::Type::kSphere:
        geom = std::make_shared<fcl::Sphered>(o.radius);
        break;
    }
    auto obj = std::make_unique<fcl::CollisionObjectd>(geom, rot, o.center);
    obj->computeAABB();
    raw.push_back(obj.get());
    impl_->objects.push_back(std::move(obj));
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
}

FclScene::~FclScene() = default;

bool FclScene::collides(const Eigen::Vector3d& p, double r) const {
  if (impl_->objects.empty()) return false;
  fcl::CollisionObjectd q(std::make_shared<fcl::Sphered>(r), Eigen::Matrix3d::Identity(), p);
  q.computeAABB();
  fcl::DefaultCollisionData<double> data;
  impl_->manager.collide(&q, &data, fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

double FclScene::distance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest) const {
  if (impl_->objects.empty()) {
    if (nearest) *nearest = p;
    return std::numeric_limits<double>::infinity();
  }
  fcl::CollisionObjectd q(impl_->point, Eigen::Matrix3d::Identity(), p);
  q.computeAABB();
  fcl::DefaultDistanceData<double> data;
  data.request.gjk_solver_type = fcl::GST_INDEP;
  data.request.enable_nearest_points = nearest != nullptr;
  impl_->manager.distance(&q, &data, fcl::DefaultDistanceFunction<double>);
  const double d = data.result.min_distance;
  if (!(d > 0.0)) {  // FCL reports -1 (or 0) in collision
    if (nearest) *nearest = p;
    return 0.0;
  }
  if (nearest) {
    // The query may be either object of the pair: take the nearest point not on it.
    const bool first_is_query = data.result.o1 == impl_->point.get();
    *nearest = data.result.nearest_points[first_is_query ? 1 : 0];
  }
  return d;
}

}  // namespace ompl_kino_ro::collision::detail
