#include "freecut/engine/physics.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <unordered_map>
#include <unordered_set>

namespace freecut::engine {

namespace {

btVector3 toBullet(const glm::dvec3& v) {
    return {btScalar(v.x), btScalar(v.y), btScalar(v.z)};
}
btVector3 toBullet(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
glm::vec3 fromBullet(const btVector3& v) {
    return {float(v.x()), float(v.y()), float(v.z())};
}

btQuaternion toBullet(const glm::dquat& q) {
    return {btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)};
}
glm::dquat fromBullet(const btQuaternion& q) {
    return {q.w(), q.x(), q.y(), q.z()};
}

/// The body frame's pose: the entity origin (the centre of mass) and its rotation turned by the principal axes.
btTransform bodyPose(const Transform& transform, const RigidBody& body) {
    const glm::dquat rotation = glm::dquat(transform.rotation) * body.principalRotation;
    return btTransform(toBullet(glm::normalize(rotation)), toBullet(transform.position));
}

/// What physics last wrote to (or read from) the components, to tell outside changes apart.
struct Written {
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 linearVelocity{0.0f};
    glm::vec3 angularVelocity{0.0f};
};

struct Body {
    Entity entity;
    std::vector<std::unique_ptr<btConvexHullShape>> hulls;
    std::unique_ptr<btCompoundShape> compound;  ///< with several hulls
    btCollisionShape* shape = nullptr;          ///< the compound or the single hull
    std::unique_ptr<btRigidBody> rigidBody;
    Written written;
};

}  // namespace

struct PhysicsWorld::Impl {
    PhysicsOptions options;
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{&configuration};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
    std::unique_ptr<btStaticPlaneShape> groundShape;
    std::unique_ptr<btRigidBody> ground;
    std::unordered_map<std::uint32_t, Body> bodies;
    std::uint32_t nextBodyId = 1;
    double accumulator = 0.0;
    double simulated = 0.0;

    explicit Impl(const PhysicsOptions& o) : options(o) {
        world.setGravity(toBullet(options.gravity));
        if (options.ground) {
            groundShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), btScalar(options.groundHeight));
            ground =
                std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, groundShape.get()));
            ground->setFriction(options.groundFriction);
            ground->setRestitution(options.groundRestitution);
            world.addRigidBody(ground.get());
        }
    }
    ~Impl() {
        for (auto& [id, body] : bodies) world.removeRigidBody(body.rigidBody.get());
        if (ground) world.removeRigidBody(ground.get());
    }

    void remove(std::unordered_map<std::uint32_t, Body>::iterator it) {
        world.removeRigidBody(it->second.rigidBody.get());
        bodies.erase(it);
    }

    static void makeShape(Body& body, const Collider& collider) {
        for (const std::vector<glm::vec3>& points : collider.hulls) {
            auto& hull = body.hulls.emplace_back(std::make_unique<btConvexHullShape>());
            for (const glm::vec3& p : points) hull->addPoint(toBullet(p), false);
            hull->recalcLocalAabb();
            hull->setMargin(collider.margin);
        }
        if (body.hulls.size() == 1) {
            body.shape = body.hulls.front().get();
            return;
        }
        body.compound = std::make_unique<btCompoundShape>(true, static_cast<int>(body.hulls.size()));
        for (auto& hull : body.hulls) body.compound->addChildShape(btTransform::getIdentity(), hull.get());
        body.shape = body.compound.get();
    }

    void create(Entity entity, Transform& transform, RigidBody& rigidBody, const Collider& collider) {
        Body body;
        body.entity = entity;
        makeShape(body, collider);
        const bool dynamic = rigidBody.mass > 0.0;
        const btScalar mass = dynamic ? btScalar(rigidBody.mass) : btScalar(0);
        const btVector3 inertia = dynamic ? toBullet(rigidBody.principalInertia) : btVector3(0, 0, 0);
        btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, body.shape, inertia);
        info.m_startWorldTransform = bodyPose(transform, rigidBody);
        info.m_friction = rigidBody.friction;
        info.m_restitution = rigidBody.restitution;
        info.m_linearDamping = rigidBody.linearDamping;
        info.m_angularDamping = rigidBody.angularDamping;
        body.rigidBody = std::make_unique<btRigidBody>(info);
        body.rigidBody->setLinearVelocity(toBullet(rigidBody.linearVelocity));
        body.rigidBody->setAngularVelocity(toBullet(rigidBody.angularVelocity));
        // Continuous collision for small fast pieces: sweep a sphere inside the hull once a step moves
        // the body by more than half its smallest half-extent.
        btVector3 low, high;
        body.shape->getAabb(btTransform::getIdentity(), low, high);
        const btVector3 extent = high - low;
        const btScalar halfExtent = btScalar(0.5) * extent[extent.minAxis()];
        body.rigidBody->setCcdMotionThreshold(btScalar(0.5) * halfExtent);
        body.rigidBody->setCcdSweptSphereRadius(btScalar(0.5) * halfExtent);
        world.addRigidBody(body.rigidBody.get());
        body.written = {transform.position, transform.rotation, rigidBody.linearVelocity, rigidBody.angularVelocity};
        rigidBody.bodyId = nextBodyId++;
        bodies.emplace(rigidBody.bodyId, std::move(body));
    }

    /// Transform or velocity edited since physics last wrote them: push them into Bullet.
    static void pushOutsideChanges(Body& body, const Transform& transform, const RigidBody& rigidBody) {
        btRigidBody& rb = *body.rigidBody;
        bool changed = false;
        if (transform.position != body.written.position || transform.rotation != body.written.rotation) {
            rb.setWorldTransform(bodyPose(transform, rigidBody));
            changed = true;
        }
        if (rigidBody.linearVelocity != body.written.linearVelocity ||
            rigidBody.angularVelocity != body.written.angularVelocity) {
            rb.setLinearVelocity(toBullet(rigidBody.linearVelocity));
            rb.setAngularVelocity(toBullet(rigidBody.angularVelocity));
            changed = true;
        }
        if (changed) rb.activate(true);
    }

    static void pullState(Body& body, Transform& transform, RigidBody& rigidBody) {
        const btRigidBody& rb = *body.rigidBody;
        const btTransform& pose = rb.getWorldTransform();
        transform.position = fromBullet(pose.getOrigin());
        transform.rotation =
            glm::quat(glm::normalize(fromBullet(pose.getRotation()) * glm::conjugate(rigidBody.principalRotation)));
        rigidBody.linearVelocity = fromBullet(rb.getLinearVelocity());
        rigidBody.angularVelocity = fromBullet(rb.getAngularVelocity());
        rigidBody.sleeping = !rb.isActive();
        body.written = {transform.position, transform.rotation, rigidBody.linearVelocity, rigidBody.angularVelocity};
    }
};

PhysicsWorld::PhysicsWorld(const PhysicsOptions& options) : impl_(std::make_unique<Impl>(options)) {}
PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

const PhysicsOptions& PhysicsWorld::options() const {
    return impl_->options;
}
std::size_t PhysicsWorld::bodyCount() const {
    return impl_->bodies.size();
}
double PhysicsWorld::simulatedSeconds() const {
    return impl_->simulated;
}

void syncBodies(Registry& registry, PhysicsWorld& physics) {
    PhysicsWorld::Impl& impl = *physics.impl_;
    std::unordered_set<std::uint32_t> keep;
    registry.each<Transform, RigidBody, Collider>(
        [&](Entity entity, Transform& transform, RigidBody& rigidBody, const Collider& collider) {
            if (transform.parent != kNullEntity || collider.pointCount() == 0) return;
            auto it = impl.bodies.find(rigidBody.bodyId);
            if (it == impl.bodies.end() || it->second.entity != entity) {
                impl.create(entity, transform, rigidBody, collider);
            } else {
                PhysicsWorld::Impl::pushOutsideChanges(it->second, transform, rigidBody);
            }
            keep.insert(rigidBody.bodyId);
        });
    for (auto it = impl.bodies.begin(); it != impl.bodies.end();) {
        auto next = std::next(it);
        if (!keep.count(it->first)) impl.remove(it);
        it = next;
    }
}

int physicsSystem(Registry& registry, PhysicsWorld& physics, double frameSeconds) {
    syncBodies(registry, physics);
    PhysicsWorld::Impl& impl = *physics.impl_;
    if (!(frameSeconds > 0.0) || !std::isfinite(frameSeconds)) return 0;
    impl.accumulator += frameSeconds;
    int steps = 0;
    while (impl.accumulator >= impl.options.fixedStep && steps < impl.options.maxStepsPerFrame) {
        impl.world.stepSimulation(btScalar(impl.options.fixedStep), 0);
        impl.accumulator -= impl.options.fixedStep;
        impl.simulated += impl.options.fixedStep;
        ++steps;
    }
    if (steps == impl.options.maxStepsPerFrame) impl.accumulator = std::fmod(impl.accumulator, impl.options.fixedStep);
    for (auto& [id, body] : impl.bodies) {
        PhysicsWorld::Impl::pullState(body, registry.get<Transform>(body.entity), registry.get<RigidBody>(body.entity));
    }
    return steps;
}

}  // namespace freecut::engine
