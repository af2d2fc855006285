// NumberText.java - Java 17's Float.toString and Double.toString of many values, one line each:
// "<double bits hex> <Double.toString> <float bits hex> <Float.toString>". The reference for
// the C++ digits (runtime/core/java_number.cpp): test pde_number.
import java.util.Random;

public class NumberText {
  public static void main(String[] a) {
    Random r = new Random(1);
    StringBuilder sb = new StringBuilder();
    int n = Integer.parseInt(a[0]);
    for (int i = 0; i < n; i++) {
      double d;
      float f;
      switch (i % 8) {
        case 0: d = Double.longBitsToDouble(r.nextLong()); f = Float.intBitsToFloat(r.nextInt()); break;
        case 1: d = r.nextDouble() * Math.pow(10, r.nextInt(20) - 10); f = r.nextFloat() * (float) Math.pow(10, r.nextInt(20) - 10); break;
        case 2: d = (double) (r.nextInt(2000000) - 1000000) / (r.nextInt(1000) + 1); f = (float) (r.nextInt(2000000) - 1000000) / (r.nextInt(1000) + 1); break;
        case 3: d = i / 100.0; f = i / 100.0f; break;
        case 4: d = Math.pow(10, r.nextInt(600) - 300) * (r.nextInt(9) + 1); f = (float) Math.pow(10, r.nextInt(80) - 40) * (r.nextInt(9) + 1); break;
        case 5: d = Double.longBitsToDouble(r.nextLong() & 0x000fffffffffffffL); f = Float.intBitsToFloat(r.nextInt(0x00800000)); break;
        case 6: d = (double) i * i * i * 7919; f = (float) i * 1024 + 0.5f; break;
        default: d = Math.scalb(1.0, r.nextInt(2000) - 1000); f = (float) (1 << (i % 31)); break;
      }
      sb.append(Long.toHexString(Double.doubleToRawLongBits(d))).append(' ').append(d).append(' ')
        .append(Integer.toHexString(Float.floatToRawIntBits(f))).append(' ').append(f).append('\n');
    }
    System.out.print(sb);
  }
}
