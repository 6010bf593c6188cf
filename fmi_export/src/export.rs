//! [`export_fmu!`]: the one line an FMU crate writes to become an FMI 2.0 Co-Simulation FMU.

/// Emits, in the invoking crate, one `#[unsafe(no_mangle)] extern "C"` function for every
/// FMI 2.0 common and Co-Simulation function, each a one-line call of the generic
/// implementation in [`fmi_export::ffi`](crate::ffi) for the given model, plus a compile-time
/// check that each has exactly the signature of its `fmi2…TYPE` typedef from the standard's
/// headers (bindgen output in `fmi-sys`).
///
/// ```ignore
/// fmi_export::export_fmu!(MyModel);
/// ```
///
/// Invoke it once, at the crate root of a thin `cdylib` crate that holds nothing else
/// (`fmu_plant/cdylib/`: `crate-type = ["cdylib", "rlib"]` so that `cargo test` builds the
/// library before the tests that load it). It also defines a hidden module `__fmi2` there.
/// The model stays in its own crate without the macro, so tests, benches and other FMUs link
/// any number of models into one binary: two invocations in one binary would be duplicate
/// `fmi2…` symbols. (A cargo feature cannot make that choice: a workspace build unifies the
/// features of a crate across every package that depends on it.)
///
/// What the macro cannot do for the crate: keep `fmi-sys`'s own `#[no_mangle]
/// callback_log` out of the library's exports. `build = "../../fmi_export/cdylib_build.rs"`
/// (a linker version script) does, and `fmi_host::conformance` checks the result.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[doc(hidden)]
        #[allow(unused_imports, non_camel_case_types, non_upper_case_globals)]
        pub mod __fmi2 {
            pub use $crate::fmi_sys::fmi2::*;
        }

        /// `fmi2GetTypesPlatform`, exported for the C host.
        #[allow(non_snake_case)]
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_types_platform()
        }
        const _: __fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

        /// `fmi2GetVersion`, exported for the C host.
        #[allow(non_snake_case)]
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_version()
        }
        const _: __fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);

        /// `fmi2FreeInstance`, exported for the C host.
        ///
        /// # Safety
        /// Called by an FMI host with arguments as the FMI 2.0 standard describes.
        #[allow(non_snake_case)]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: __fmi2::fmi2Component) {
            unsafe { $crate::ffi::free_instance::<$model>(c) }
        }
        const _: __fmi2::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

        $crate::__export_fmi2_functions! { $model;
            fmi2Instantiate: fmi2InstantiateTYPE = instantiate(
                instanceName: __fmi2::fmi2String,
                fmuType: __fmi2::fmi2Type,
                fmuGUID: __fmi2::fmi2String,
                fmuResourceLocation: __fmi2::fmi2String,
                functions: *const __fmi2::fmi2CallbackFunctions,
                visible: __fmi2::fmi2Boolean,
                loggingOn: __fmi2::fmi2Boolean
            ) -> __fmi2::fmi2Component;
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE = set_debug_logging(
                c: __fmi2::fmi2Component,
                loggingOn: __fmi2::fmi2Boolean,
                nCategories: usize,
                categories: *const __fmi2::fmi2String
            ) -> __fmi2::fmi2Status;
            fmi2SetupExperiment: fmi2SetupExperimentTYPE = setup_experiment(
                c: __fmi2::fmi2Component,
                toleranceDefined: __fmi2::fmi2Boolean,
                tolerance: __fmi2::fmi2Real,
                startTime: __fmi2::fmi2Real,
                stopTimeDefined: __fmi2::fmi2Boolean,
                stopTime: __fmi2::fmi2Real
            ) -> __fmi2::fmi2Status;
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE =
                enter_initialization_mode(c: __fmi2::fmi2Component) -> __fmi2::fmi2Status;
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE =
                exit_initialization_mode(c: __fmi2::fmi2Component) -> __fmi2::fmi2Status;
            fmi2Terminate: fmi2TerminateTYPE =
                terminate(c: __fmi2::fmi2Component) -> __fmi2::fmi2Status;
            fmi2Reset: fmi2ResetTYPE = reset(c: __fmi2::fmi2Component) -> __fmi2::fmi2Status;
            fmi2GetReal: fmi2GetRealTYPE = get_real(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *mut __fmi2::fmi2Real
            ) -> __fmi2::fmi2Status;
            fmi2GetInteger: fmi2GetIntegerTYPE = get_integer(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *mut __fmi2::fmi2Integer
            ) -> __fmi2::fmi2Status;
            fmi2GetBoolean: fmi2GetBooleanTYPE = get_boolean(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *mut __fmi2::fmi2Boolean
            ) -> __fmi2::fmi2Status;
            fmi2GetString: fmi2GetStringTYPE = get_string(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *mut __fmi2::fmi2String
            ) -> __fmi2::fmi2Status;
            fmi2SetReal: fmi2SetRealTYPE = set_real(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *const __fmi2::fmi2Real
            ) -> __fmi2::fmi2Status;
            fmi2SetInteger: fmi2SetIntegerTYPE = set_integer(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *const __fmi2::fmi2Integer
            ) -> __fmi2::fmi2Status;
            fmi2SetBoolean: fmi2SetBooleanTYPE = set_boolean(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *const __fmi2::fmi2Boolean
            ) -> __fmi2::fmi2Status;
            fmi2SetString: fmi2SetStringTYPE = set_string(
                c: __fmi2::fmi2Component,
                vr: *const __fmi2::fmi2ValueReference,
                nvr: usize,
                value: *const __fmi2::fmi2String
            ) -> __fmi2::fmi2Status;
            fmi2GetFMUstate: fmi2GetFMUstateTYPE = get_fmu_state(
                c: __fmi2::fmi2Component,
                FMUstate: *mut __fmi2::fmi2FMUstate
            ) -> __fmi2::fmi2Status;
            fmi2SetFMUstate: fmi2SetFMUstateTYPE = set_fmu_state(
                c: __fmi2::fmi2Component,
                FMUstate: __fmi2::fmi2FMUstate
            ) -> __fmi2::fmi2Status;
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE = free_fmu_state(
                c: __fmi2::fmi2Component,
                FMUstate: *mut __fmi2::fmi2FMUstate
            ) -> __fmi2::fmi2Status;
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE =
                serialized_fmu_state_size(
                    c: __fmi2::fmi2Component,
                    FMUstate: __fmi2::fmi2FMUstate,
                    size: *mut usize
                ) -> __fmi2::fmi2Status;
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE = serialize_fmu_state(
                c: __fmi2::fmi2Component,
                FMUstate: __fmi2::fmi2FMUstate,
                serializedState: *mut __fmi2::fmi2Byte,
                size: usize
            ) -> __fmi2::fmi2Status;
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE = de_serialize_fmu_state(
                c: __fmi2::fmi2Component,
                serializedState: *const __fmi2::fmi2Byte,
                size: usize,
                FMUstate: *mut __fmi2::fmi2FMUstate
            ) -> __fmi2::fmi2Status;
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE =
                get_directional_derivative(
                    c: __fmi2::fmi2Component,
                    vUnknown_ref: *const __fmi2::fmi2ValueReference,
                    nUnknown: usize,
                    vKnown_ref: *const __fmi2::fmi2ValueReference,
                    nKnown: usize,
                    dvKnown: *const __fmi2::fmi2Real,
                    dvUnknown: *mut __fmi2::fmi2Real
                ) -> __fmi2::fmi2Status;
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE =
                set_real_input_derivatives(
                    c: __fmi2::fmi2Component,
                    vr: *const __fmi2::fmi2ValueReference,
                    nvr: usize,
                    order: *const __fmi2::fmi2Integer,
                    value: *const __fmi2::fmi2Real
                ) -> __fmi2::fmi2Status;
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE =
                get_real_output_derivatives(
                    c: __fmi2::fmi2Component,
                    vr: *const __fmi2::fmi2ValueReference,
                    nvr: usize,
                    order: *const __fmi2::fmi2Integer,
                    value: *mut __fmi2::fmi2Real
                ) -> __fmi2::fmi2Status;
            fmi2DoStep: fmi2DoStepTYPE = do_step(
                c: __fmi2::fmi2Component,
                currentCommunicationPoint: __fmi2::fmi2Real,
                communicationStepSize: __fmi2::fmi2Real,
                noSetFMUStatePriorToCurrentPoint: __fmi2::fmi2Boolean
            ) -> __fmi2::fmi2Status;
            fmi2CancelStep: fmi2CancelStepTYPE =
                cancel_step(c: __fmi2::fmi2Component) -> __fmi2::fmi2Status;
            fmi2GetStatus: fmi2GetStatusTYPE = get_status(
                c: __fmi2::fmi2Component,
                s: __fmi2::fmi2StatusKind,
                value: *mut __fmi2::fmi2Status
            ) -> __fmi2::fmi2Status;
            fmi2GetRealStatus: fmi2GetRealStatusTYPE = get_real_status(
                c: __fmi2::fmi2Component,
                s: __fmi2::fmi2StatusKind,
                value: *mut __fmi2::fmi2Real
            ) -> __fmi2::fmi2Status;
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE = get_integer_status(
                c: __fmi2::fmi2Component,
                s: __fmi2::fmi2StatusKind,
                value: *mut __fmi2::fmi2Integer
            ) -> __fmi2::fmi2Status;
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE = get_boolean_status(
                c: __fmi2::fmi2Component,
                s: __fmi2::fmi2StatusKind,
                value: *mut __fmi2::fmi2Boolean
            ) -> __fmi2::fmi2Status;
            fmi2GetStringStatus: fmi2GetStringStatusTYPE = get_string_status(
                c: __fmi2::fmi2Component,
                s: __fmi2::fmi2StatusKind,
                value: *mut __fmi2::fmi2String
            ) -> __fmi2::fmi2Status;
        }
    };
}

/// The repetitive part of [`export_fmu!`]: one thin exported function and one signature
/// check per line.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_functions {
    ($model:ty; $(
        $name:ident : $typedef:ident = $imp:ident ( $($arg:ident : $ty:ty),* ) -> $ret:ty;
    )*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`, exported for the C host.")]
            ///
            /// # Safety
            /// Called by an FMI host with arguments as the FMI 2.0 standard describes.
            #[allow(non_snake_case)]
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                unsafe { $crate::ffi::$imp::<$model>($($arg),*) }
            }
            const _: __fmi2::$typedef = Some($name);
        )*
    };
}
