/**
 * Int edges.
 *
 * Static mode. The corners of Java's whole numbers, where C++ would trap
 * or leave the answer undefined: MIN / -1, shifts by more than the width
 * (and by a long count), a long shifted past 63, casts of huge floats.
 */

int a = -2147483648;
int m = -1;
println(a / m);
println(a % m);
long b = -9223372036854775807L - 1;
long lm = -1;
println(b / lm);
println(b % lm);
println(a * m);
println(-a);
println(Math.abs(a));
int sh = 40;
println(1 << sh);
println(-1 >>> sh);
println(1L << 70);
long cnt = 33;
println((1 << cnt) + " " + (1L << cnt) + " " + (-1L >>> 60) + " " + ((char) 3 << 2));
float z = 0;
println(5.0 % z);
println(7 % 3 + " " + (-7) % 3 + " " + 7 % -3);
println((char) 65 + "" + (char) 97);
println((int) 'z' + 1);
println(Math.round(2.5) + " " + Math.round(-2.5));
println((long) 1e19 + " " + (int) Float.NEGATIVE_INFINITY);
println(Integer.parseInt("-123") + 1);
