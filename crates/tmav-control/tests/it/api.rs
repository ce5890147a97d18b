//! What the crate promises a user at the type level: the main types can be sent to and shared
//! between threads (a sweep runs one controller per thread), cloned and printed, and every
//! error is a `std::error::Error` whose message names the part and the rule. These are
//! compile-time checks plus one message check; no tolerance is involved.

use glam::DVec3;
use tmav_control::{
    AttitudeController, AttitudeStage, Command, ControlAllocator, ControlError, ControllerStack,
    FeedforwardTensionController, ForceVectorController, HangingTether, Observation,
    PositionController, PositionStage, ProgramCommandError, ReferenceShaper, SecondOrderDesign,
    StackConfig, StackState, Target, TensionController, WinchStage,
};

fn send_sync_clone_debug<T: Send + Sync + Clone + std::fmt::Debug>() {}
fn error<E: std::error::Error + Send + Sync + 'static>() {}

#[test]
fn main_types_are_send_sync_clone_and_debug() {
    send_sync_clone_debug::<PositionController>();
    send_sync_clone_debug::<AttitudeController>();
    send_sync_clone_debug::<TensionController>();
    send_sync_clone_debug::<ForceVectorController>();
    send_sync_clone_debug::<FeedforwardTensionController>();
    send_sync_clone_debug::<ReferenceShaper>();
    send_sync_clone_debug::<HangingTether>();
    send_sync_clone_debug::<ControlAllocator>();
    send_sync_clone_debug::<ControllerStack>();
    send_sync_clone_debug::<StackState>();
    send_sync_clone_debug::<Observation>();
    send_sync_clone_debug::<Target>();
    send_sync_clone_debug::<Command>();
    send_sync_clone_debug::<SecondOrderDesign>();
    error::<ControlError>();
    error::<ProgramCommandError>();
}

/// A stack that leaves the flight to a program refuses a program command without one, and the
/// refusal reads as an error naming the part (so `?` into `Box<dyn Error>` carries it).
#[test]
fn a_refused_program_command_is_an_error_naming_the_part() {
    let mut stack = ControllerStack::new(StackConfig {
        position: PositionStage::Program,
        attitude: AttitudeStage::Ideal,
        winch: WinchStage::None,
        thrust_axis_body: DVec3::Z,
        dt: 0.002,
        rotors: None,
    });
    let observation = Observation::at_rest(0.0, DVec3::ZERO);
    let target = Target::at(DVec3::Z);
    let refused = stack.command_with(&observation, &target, &Command::NONE).unwrap_err();
    assert_eq!(refused.part, "flight");
    let boxed: Box<dyn std::error::Error> = Box::new(refused.clone());
    assert_eq!(boxed.to_string(), format!("program's command: flight: {}", refused.reason));
}
