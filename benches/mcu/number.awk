# The tables' number format, shared by readme.awk and tiers.awk (awk -f number.awk -f …):
# 1234.5 -> "1 235", rounded half up, in groups of three; an empty field is "—".
function n(x,    s, out) {
    if (x == "") return "—"
    s = sprintf("%d", int(x + 0.5))
    out = ""
    while (length(s) > 3) {
        out = " " substr(s, length(s) - 2) out
        s = substr(s, 1, length(s) - 3)
    }
    return s out
}
