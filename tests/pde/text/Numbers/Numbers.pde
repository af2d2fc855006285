/**
 * Numbers.
 *
 * Static mode (no functions): the whole text runs once. How Processing's
 * numbers behave: int arithmetic that wraps, integer division, float text
 * as Java writes it, casts that saturate, char and byte, long and double.
 */

int big = 2147483647;
println(big + 1);             // wraps to -2147483648
println(big * 2);
int a = 7, b = -2;
println(a / b);               // integer division truncates toward zero
println(a % b);
println(-7 % 3);
println(7 / 2 * 2.0);
println(1.0 / 3);             // 1.0 is a float in Processing
println(1.0d / 3);            // a double
println(0.1 + 0.2);
println(0.1d + 0.2d);
println(100.0 / 3);
println(1e7);
println(1.5e-5);
println(123456789.0);
println(-0.0);
println(3 / 2);
float f = 3 / 2;              // int division first
println(f);
println((int) 3.99);
println((int) -3.99);
println(int(2.5e10));         // saturates
println((int) (0.0 / 0.0));   // NaN becomes 0
println((long) 1e30);
println(int('A'));
char c = 'A';
c++;
println(c);
println(c + 1);
println((char) (c + 1));
println("" + c + 1);
byte by = (byte) 200;
println(by);
by += 100;
println(by);
long l = 1L << 40;
println(l);
println(l * l);
println(-8 >> 1);
println(-8 >>> 28);
println(1 << 33);             // Java shifts by 33 % 32
int h = 0xFFFF0000;
println(h);
println(#FF8800);
color orange = #FF8800;
println((orange >> 16) & 0xFF);
println(orange & 0xFF);
int i = 10;
i += 2.7;                     // i = (int) (i + 2.7)
println(i);
i *= 1.5;
println(i);
i -= 0.5;
println(i);
double d = Math.sqrt(2);
println(d);
println((float) d);
println(Math.PI);
println(PI);
println(5 == 5.0);
println(10 > 3 ? "yes" : "no");
boolean t = true, u = false;
println(t & u);
println(t ^ u);
println(!t || u);
println(Integer.MAX_VALUE);
println(Float.MAX_VALUE);
println(0x7fffffff + 1 == Integer.MIN_VALUE);
println(Math.abs(-5) + Math.max(3, 8) + Math.min(2.5, 1.5));
println(round(2.5) + " " + round(-2.5) + " " + floor(-1.5) + " " + ceil(1.2));
println(sqrt(2) + " " + pow(2, 10) + " " + abs(-3.5));
println(map(5, 0, 10, 0, 100));
println(constrain(150, 0, 100) + " " + min(3, 7) + " " + max(2.5, 1.5));
println(sq(1.1));
println(12345.678f + 0.001f);
