<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE speech [
  <!ENTITY secret SYSTEM "file:///etc/passwd">
]>
<speech>&secret;</speech>
