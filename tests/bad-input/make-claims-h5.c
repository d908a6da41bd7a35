/* Writes files/claims-1e9-samples.h5 of the bad-input corpus: one passage of the
 * preset (yang-zhuang, span 2, 400 Hz, S01..S32) whose strain_ue claims 32 x 10^9
 * samples. The dataset is chunked and no chunk is written, so the file is a few kB;
 * the reader must refuse it from its shape, before allocating anything.
 *   cc make-claims-h5.c $(pkg-config --cflags --libs hdf5) -o /tmp/mk && /tmp/mk files/claims-1e9-samples.h5
 */
#include <hdf5.h>
#include <stdio.h>
#include <string.h>

static void str_attr(hid_t g, const char *name, const char *v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(g, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, &v);
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}

static void num_attr(hid_t g, const char *name, hid_t ftype, hid_t mtype, const void *v) {
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(g, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, mtype, v);
  H5Aclose(a);
  H5Sclose(s);
}

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  hid_t f = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) return 1;
  hid_t p = H5Gcreate2(f, "passages", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char *id = "2026-11-03T08:15:02Z-claims";
  hid_t g = H5Gcreate2(p, id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  str_attr(g, "format", "strainwatch-record 1");
  str_attr(g, "bridge", "yang-zhuang");
  unsigned span = 2;
  num_attr(g, "span", H5T_STD_U32LE, H5T_NATIVE_UINT, &span);
  str_attr(g, "passage", id);
  str_attr(g, "start_utc", "2026-11-03T08:15:02Z");
  double rate = 400;
  num_attr(g, "sample_rate_hz", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &rate);
  str_attr(g, "unit", "microstrain");
  char ids[32][4];
  const char *ptr[32];
  for (int i = 0; i < 32; i++) {
    snprintf(ids[i], sizeof ids[i], "S%02d", i + 1);
    ptr[i] = ids[i];
  }
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  hsize_t n = 32;
  hid_t s = H5Screate_simple(1, &n, NULL);
  hid_t d = H5Dcreate2(g, "channels", t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptr);
  H5Dclose(d);
  H5Sclose(s);
  H5Tclose(t);
  hsize_t dims[2] = {32, 1000000000ULL}, chunk[2] = {1, 4096};
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  s = H5Screate_simple(2, dims, NULL);
  d = H5Dcreate2(g, "strain_ue", H5T_IEEE_F64LE, s, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dclose(d);
  H5Sclose(s);
  H5Pclose(dcpl);
  H5Gclose(g);
  H5Gclose(p);
  return H5Fclose(f) < 0;
}
