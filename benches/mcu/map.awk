# Reads `llvm-objdump -d --demangle` of a Thumb or RISC-V ELF; writes, for every instruction,
# "pc<TAB>M0 cycles<TAB>kind<TAB>fall-through pc<TAB>function<TAB>entry" (pc as 8 hex digits, as
# QEMU's trace prints it). kind is "c" for a conditional branch (2 more cycles when taken), "-"
# else; entry is 1 for a function's first instruction (its executions are the calls), 0 else.
# Variable isa: "thumb" (the default) or "riscv"; RISC-V has no cycle model (every instruction
# gets 1, which report.awk does not use), only its conditional branches are marked.
#
# Cortex-M0 timing (ARM DDI 0432C, table 3-1), zero wait states: loads and stores 2; LDM, STM,
# PUSH, POP 1 + N (N registers); POP with PC 4 + N (N registers besides PC); B 3; B<cond> 1, or 3
# taken; BL 4; BX, BLX 3; MOV or ADD to PC 3; MSR, MRS, DMB, DSB, ISB 4; everything else
# (MULS included: the single-cycle multiplier) 1.
function hex(s,    i, v) {
    v = 0
    for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
    return v
}
function registers(ops,    list, parts, n, i, r) {
    list = ops
    sub(/^[^{]*\{/, "", list)
    sub(/\}.*$/, "", list)
    n = split(list, parts, ",")
    r = 0
    for (i = 1; i <= n; i++) {
        # A range r4-r7 counts every register in it.
        if (match(parts[i], /r[0-9]+-r[0-9]+/)) {
            split(parts[i], ends, "-")
            gsub(/[^0-9]/, "", ends[1]); gsub(/[^0-9]/, "", ends[2])
            r += ends[2] - ends[1] + 1
        } else r++
    }
    return r
}
function clean(name) {
    gsub(/\$LT\$/, "<", name); gsub(/\$GT\$/, ">", name); gsub(/\$u20\$/, " ", name)
    gsub(/\$RF\$/, "\\&", name); gsub(/\$C\$/, ",", name); gsub(/\$BP\$/, "*", name)
    gsub(/\$u7b\$/, "{", name); gsub(/\$u7d\$/, "}", name); gsub(/\$u5b\$/, "[", name)
    gsub(/\$u5d\$/, "]", name); gsub(/\$u3b\$/, ";", name); gsub(/\$u27\$/, "'", name)
    gsub(/\.\./, "::", name)
    sub(/::h[0-9a-f]+$/, "", name)
    sub(/^_</, "<", name)
    return name
}
BEGIN { FS = "\t"; if (isa == "") isa = "thumb" }
# Assembler-local labels (.Lpcrel_hi0 in riscv-rt's start) stay in the function they are in.
/^[0-9a-f]+ <\.L.*>:$/ { next }
/^[0-9a-f]+ <.*>:$/ {
    func_name = $0
    sub(/^[0-9a-f]+ </, "", func_name)
    sub(/>:$/, "", func_name)
    func_name = clean(func_name)
    entry = 1
    next
}
/^ *[0-9a-f]+: / {
    head = $1
    sub(/^ */, "", head)
    addr = substr(head, 1, index(head, ":") - 1)
    bytes = substr(head, index(head, ":") + 1)
    gsub(/ +$/, "", bytes)
    sub(/^ +/, "", bytes)
    m = $2
    ops = $3
    if (m ~ /^\./) next    # data: .word, .short, .byte
    # Thumb instructions print as halfwords of 4 hex digits, RISC-V ones as one number of 4
    # (compressed) or 8 hex digits: either way two digits a byte.
    gsub(/ /, "", bytes)
    size = length(bytes) / 2
    pc = sprintf("%08x", hex(addr))
    next_pc = sprintf("%08x", hex(addr) + size)
    kind = "-"
    if (isa == "riscv") {
        c = 1
        if (m ~ /^(c\.)?b(eq|ne|lt|ge|ltu|geu|gt|le|gtu|leu)z?$/) kind = "c"
        printf "%s\t%d\t%s\t%s\t%s\t%d\n", pc, c, kind, next_pc, func_name, entry
        entry = 0
        next
    }
    sub(/\.[nw]$/, "", m)
    if (m ~ /^(ldr|str)/) c = 2
    else if (m ~ /^(ldm|stm)/) c = 1 + registers(ops)
    else if (m == "push") c = 1 + registers(ops)
    else if (m == "pop") c = (ops ~ /pc/) ? 3 + registers(ops) : 1 + registers(ops)
    else if (m == "b") c = 3
    else if (m ~ /^b(eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le)$/) { c = 1; kind = "c" }
    else if (m == "bl") c = 4
    else if (m == "bx" || m == "blx") c = 3
    else if ((m == "mov" || m == "add") && ops ~ /^pc,/) c = 3
    else if (m ~ /^(msr|mrs|dmb|dsb|isb)$/) c = 4
    else c = 1
    printf "%s\t%d\t%s\t%s\t%s\t%d\n", pc, c, kind, next_pc, func_name, entry
    entry = 0
}
