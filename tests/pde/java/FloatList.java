// FloatList.java - a stand-in for Processing's FloatList (processing.data), with the methods the .pde corpus
// uses; toString() in Processing's form.
import java.util.*;

public class FloatList implements Iterable<Float> {
  float[] data = new float[0];
  public FloatList() {}
  public FloatList(float[] values) { data = values.clone(); }
  public int size() { return data.length; }
  public float get(int i) { if (i < 0 || i >= data.length) throw new ArrayIndexOutOfBoundsException(i); return data[i]; }
  public void set(int i, float v) { if (i >= data.length) data = Arrays.copyOf(data, i + 1); data[i] = v; }
  public void append(float v) { data = Arrays.copyOf(data, data.length + 1); data[data.length - 1] = v; }
  public float remove(int i) { float v = get(i); float[] d = new float[data.length - 1]; System.arraycopy(data, 0, d, 0, i); System.arraycopy(data, i + 1, d, i, data.length - i - 1); data = d; return v; }
  public boolean hasValue(float v) { for (float x : data) if (x == v) return true; return false; }
  public void mult(int i, float a) { data[i] *= a; }
  public float min() { float m = data[0]; for (float x : data) if (x < m) m = x; return m; }
  public float max() { float m = data[0]; for (float x : data) if (x > m) m = x; return m; }
  public float sum() { double s = 0; for (float x : data) s += x; return (float) s; }
  public void sort() { Arrays.sort(data); }
  public void reverse() { for (int i = 0, j = data.length - 1; i < j; i++, j--) { float t = data[i]; data[i] = data[j]; data[j] = t; } }
  public float[] array() { return data.clone(); }
  public String join(String sep) { StringBuilder sb = new StringBuilder(); for (int i = 0; i < data.length; i++) { if (i > 0) sb.append(sep); sb.append(data[i]); } return sb.toString(); }
  public String toString() { return "FloatList size=" + size() + " [ " + join(", ") + " ]"; }
  public Iterator<Float> iterator() { List<Float> l = new ArrayList<>(); for (float x : data) l.add(x); return l.iterator(); }
}
