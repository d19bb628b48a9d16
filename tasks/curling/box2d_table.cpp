#include "tasks/curling/box2d_table.hpp"

#include <box2d/box2d.h>

namespace serene::curling {

namespace {

b2Body* create_box(b2World& world, b2BodyType type, b2Vec2 centre, float half_x, float half_y, float density,
                   float friction, float restitution) {
  b2BodyDef body;
  body.type = type;
  body.position = centre;
  if (type == b2_dynamicBody) {
    body.bullet = true;
    body.allowSleep = false;
  }
  b2Body* created = world.CreateBody(&body);
  b2PolygonShape box;
  box.SetAsBox(half_x, half_y);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = density;
  fixture.friction = friction;
  fixture.restitution = restitution;
  created->CreateFixture(&fixture);
  return created;
}

b2RevoluteJoint* create_motor_joint(b2World& world, b2Body* a, b2Body* b, b2Vec2 anchor, float limit) {
  b2RevoluteJointDef joint;
  joint.Initialize(a, b, anchor);
  joint.lowerAngle = -limit;
  joint.upperAngle = limit;
  joint.enableLimit = true;
  joint.enableMotor = true;
  joint.maxMotorTorque = kMaxMotorTorque;
  joint.motorSpeed = 0.0f;
  return static_cast<b2RevoluteJoint*>(world.CreateJoint(&joint));
}

}  // namespace

Box2dTable::Box2dTable() : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  world_->SetAllowSleeping(true);
  const float side = static_cast<float>(kTableSize), half = static_cast<float>(kTableSize / 2);
  // Creation order matters to Box2D's contact order: left, right, upper, bottom.
  b2FixtureDef defaults;
  create_box(*world_, b2_staticBody, {0.0f, half}, kWallHalfThickness, half, 0.0f, defaults.friction, 0.0f);
  create_box(*world_, b2_staticBody, {side, half}, kWallHalfThickness, half, 0.0f, defaults.friction, 0.0f);
  create_box(*world_, b2_staticBody, {half, side}, half, kWallHalfThickness, 0.0f, defaults.friction, 0.0f);
  bottom_wall_ = create_box(*world_, b2_staticBody, {half, 0.0f}, half, kWallHalfThickness, 0.0f, defaults.friction, 0.0f);
  create_dynamic_bodies();
}

Box2dTable::~Box2dTable() = default;

void Box2dTable::create_dynamic_bodies() {
  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.position = {kBallStartX, kBallStartY};
  ball_def.linearDamping = kBallLinearDamping;
  ball_def.angularDamping = kBallAngularDamping;
  ball_def.bullet = true;
  ball_def.allowSleep = false;
  ball_ = world_->CreateBody(&ball_def);
  b2CircleShape circle;
  circle.m_radius = kBallRadius;
  b2FixtureDef ball_fixture;
  ball_fixture.shape = &circle;
  ball_fixture.density = kBallDensity;
  ball_fixture.friction = kBallFriction;
  ball_fixture.restitution = kBallRestitution;
  ball_->CreateFixture(&ball_fixture);

  link0_ = create_box(*world_, b2_dynamicBody, {kTableCentre, kLink0CentreY}, kLinkHalfWidth, kLinkHalfLength,
                      kLink0Density, kLinkFriction, 0.0f);
  link1_ = create_box(*world_, b2_dynamicBody, {kTableCentre, kLink1CentreY}, kLinkHalfWidth, kLinkHalfLength,
                      kLink1Density, kLinkFriction, 0.0f);
  joint0_ = create_motor_joint(*world_, bottom_wall_, link0_, bottom_wall_->GetWorldCenter(), kJoint0Limit);
  joint1_ = create_motor_joint(*world_, link0_, link1_, {kTableCentre, kJoint1Y}, kJoint1Limit);
}

void Box2dTable::reset() {
  // Destroying a body also destroys its joints.
  world_->DestroyBody(ball_);
  world_->DestroyBody(link0_);
  world_->DestroyBody(link1_);
  create_dynamic_bodies();
}

void Box2dTable::observe(double* observation) const {
  const b2Vec2 ball = ball_->GetPosition() + b2Vec2(-kTableCentre, -kTableCentre);
  observation[0] = ball.x;
  observation[1] = ball.y;
  observation[2] = joint0_->GetJointAngle();
  observation[3] = joint1_->GetJointAngle();
  observation[4] = joint0_->GetJointSpeed();
  observation[5] = joint1_->GetJointSpeed();
}

void Box2dTable::step(const double* actions) {
  joint0_->SetMotorSpeed(motor_speed(actions[0]));
  joint1_->SetMotorSpeed(motor_speed(actions[1]));
  world_->Step(kTimeStep, kVelocityIterations, kPositionIterations);
  world_->ClearForces();
}

void Box2dTable::ball_velocity(double* velocity) const {
  velocity[0] = ball_->GetLinearVelocity().x;
  velocity[1] = ball_->GetLinearVelocity().y;
  velocity[2] = ball_->GetAngularVelocity();
}

void Box2dTable::place_ball(double x, double y, double vx, double vy) {
  ball_->SetTransform(b2Vec2(static_cast<float>(x + kTableCentre), static_cast<float>(y + kTableCentre)), 0.0f);
  ball_->SetLinearVelocity(b2Vec2(static_cast<float>(vx), static_cast<float>(vy)));
  ball_->SetAngularVelocity(0.0f);
}

}  // namespace serene::curling
