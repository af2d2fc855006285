// IntList.java - a stand-in for Processing's IntList (processing.data), with the methods the .pde corpus
// uses; toString() in Processing's form.
import java.util.*;

public class IntList implements Iterable<Integer> {
  int[] data = new int[0];
  public IntList() {}
  public IntList(int[] values) { data = values.clone(); }
  public int size() { return data.length; }
  public int get(int i) { if (i < 0 || i >= data.length) throw new ArrayIndexOutOfBoundsException(i); return data[i]; }
  public void set(int i, int v) { if (i >= data.length) data = Arrays.copyOf(data, i + 1); data[i] = v; }
  public void append(int v) { data = Arrays.copyOf(data, data.length + 1); data[data.length - 1] = v; }
  public void appendUnique(int v) { if (!hasValue(v)) append(v); }
  public int remove(int i) { int v = get(i); int[] d = new int[data.length - 1]; System.arraycopy(data, 0, d, 0, i); System.arraycopy(data, i + 1, d, i, data.length - i - 1); data = d; return v; }
  public boolean hasValue(int v) { for (int x : data) if (x == v) return true; return false; }
  public int index(int v) { for (int i = 0; i < data.length; i++) if (data[i] == v) return i; return -1; }
  public void increment(int i) { if (i >= data.length) set(i, 0); data[i]++; }
  public void add(int i, int a) { data[i] += a; }
  public void mult(int i, int a) { data[i] *= a; }
  public int min() { int m = data[0]; for (int x : data) if (x < m) m = x; return m; }
  public int max() { int m = data[0]; for (int x : data) if (x > m) m = x; return m; }
  public int sum() { long s = 0; for (int x : data) s += x; return (int) s; }
  public void sort() { Arrays.sort(data); }
  public void sortReverse() { sort(); reverse(); }
  public void reverse() { for (int i = 0, j = data.length - 1; i < j; i++, j--) { int t = data[i]; data[i] = data[j]; data[j] = t; } }
  public void shuffle(PApplet sketch) {
    int num = data.length;
    while (num > 1) { int value = (int) sketch.random(num); num--; int t = data[num]; data[num] = data[value]; data[value] = t; }
  }
  public int[] array() { return data.clone(); }
  public String join(String sep) { StringBuilder sb = new StringBuilder(); for (int i = 0; i < data.length; i++) { if (i > 0) sb.append(sep); sb.append(data[i]); } return sb.toString(); }
  public String toString() { return "IntList size=" + size() + " [ " + join(", ") + " ]"; }
  public Iterator<Integer> iterator() { List<Integer> l = new ArrayList<>(); for (int x : data) l.add(x); return l.iterator(); }
}
