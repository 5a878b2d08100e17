// armcap-bench: per-call and per-analysis times of the library's kernels.
int main() {
  return 0;
}
