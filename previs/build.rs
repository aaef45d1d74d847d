//! The page's module gets a stack large enough for the loader's scene (`Scene` of
//! `spotlight_bake::MAX_LIGHTS` lights lives on the stack while it is read, as in the checker,
//! which runs it on a 256 MiB thread); the host build is untouched.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../benches/mcu/results.csv");
    if std::env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32") {
        println!("cargo:rustc-link-arg=-zstack-size=33554432");
    }
}
