# Symbol patterns shared by firmware-check/check.sh and examples/firmware.sh (sourced by both):
# extended regular expressions over demangled symbol names.

# Soft-float routines (ARM EABI and libgcc names), Rust's float code, and the crate's f64 helpers.
readonly FLOAT_RE='^__aeabi_[fd]|^__aeabi_u?[il]2[fd]$|^__[a-z]+[sdtxh]f[23]$|^__(extend|trunc)[sdtxh]f[sdtxh]f2$|^__fix(uns)?[sdtxh]f[sdt]i$|^__float(un)?[sdt]i[sdtxh]f$|compiler_builtins::float::|^libm::|core::num::(flt2dec|dec2flt)|[<( ]f(32|64)( as|>|\)|$)|spotlight::math::'

# The scene loader (spotlight-scene): a baked firmware links none of it.
readonly LOADER_RE='spotlight_scene::'

# core::fmt's machinery: a panic that formats its message, or a Debug/Display impl kept.
readonly FMT_RE='core::fmt::|as core::fmt::(Debug|Display)>::fmt'
