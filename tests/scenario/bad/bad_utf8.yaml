# expect: 2: byte 0xff is not valid UTF-8
name: cafÿ
track: {path: [{straight: 1}], closed: false}
