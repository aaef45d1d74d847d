//! The page's module gets a stack deep enough for the loader's readers, which recurse once per
//! nesting level up to `Options::HOST`'s 1 024 (a load that deep needs `Options::HOST_STACK`,
//! 8 MiB, natively; the checker runs it on a 256 MiB thread); the host build is untouched.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../benches/mcu/results.csv");
    if std::env::var("CARGO_CFG_TARGET_ARCH").as_deref() == Ok("wasm32") {
        println!("cargo:rustc-link-arg=-zstack-size=33554432");
    }
}
